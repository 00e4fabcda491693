#include "widgets/grasp_table.hpp"

#include <QAbstractTableModel>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>
#include <iterator>

namespace gw::widgets {

namespace {

/// The terms of the global quality (grasp_quality.hpp), one column each after "quality".
struct TermColumn {
  const char* header;  // shown
  const char* csv;     // CSV column
  double QualityTerms::*value;
};
constexpr TermColumn kTermColumns[] = {
    {"Q α", "q_alpha", &QualityTerms::alpha},      {"Q β", "q_beta", &QualityTerms::beta},
    {"Q γ", "q_gamma", &QualityTerms::gamma},      {"Q open", "q_opening", &QualityTerms::opening},
    {"torque", "q_torque", &QualityTerms::torque}, {"jaw", "q_jaw", &QualityTerms::jaw},
    {"range", "q_range", &QualityTerms::range},    {"ends", "q_ends", &QualityTerms::ends},
    {"gap", "q_gap", &QualityTerms::gap}};
constexpr int kTermCount = static_cast<int>(std::size(kTermColumns));

}  // namespace

class GraspTableModel : public QAbstractTableModel {
 public:
  // Quality, then one column per term (kTermColumns), then the failing criteria.
  enum Col {
    Rank,
    Type,
    A1,
    A2,
    B1,
    B2,
    G,
    Open,
    Quality,
    FirstTerm,
    Failed = FirstTerm + kTermCount,
    NCols
  };
  std::shared_ptr<const FrameResult> frame;
  int selected = -1;

  const std::vector<Grasp>* grasps() const { return frame ? &frame->left_search.grasps : nullptr; }
  int rowCount(const QModelIndex& = {}) const override {
    return grasps() ? static_cast<int>(grasps()->size()) : 0;
  }
  int columnCount(const QModelIndex& = {}) const override { return NCols; }

  QVariant headerData(int s, Qt::Orientation o, int role) const override {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* h[] = {"#",      "type",   "α1 (°)",       "α2 (°)", "β1 (°)",
                              "β2 (°)", "γ (px)", "opening (px)", "quality"};
    if (s >= FirstTerm && s < Failed) return QString::fromUtf8(kTermColumns[s - FirstTerm].header);
    return QString::fromUtf8(s == Failed ? "failing criteria" : h[s]);
  }

  static bool failed(const GraspEvaluation& e, Criterion c) {
    for (const auto& k : e.checks)
      if (k.criterion == c) return k.failed;
    return false;
  }

  QVariant data(const QModelIndex& idx, int role) const override {
    const Grasp& g = (*grasps())[static_cast<std::size_t>(idx.row())];
    const GraspEvaluation& e = g.eval;
    const int c = idx.column();
    if (role == Qt::DisplayRole) {
      switch (c) {
        case Rank:
          return idx.row() == selected ? QStringLiteral("%1 ★").arg(idx.row()) : QString::number(idx.row());
        case Type:
          return QString::fromLatin1(name(g.type));
        case A1:
          return QString::number(e.alpha1_deg, 'f', 1);
        case A2:
          return QString::number(e.alpha2_deg, 'f', 1);
        case B1:
          return QString::number(e.beta1_deg, 'f', 1);
        case B2:
          return QString::number(e.beta2_deg, 'f', 1);
        case G:
          return QString::number(e.gamma_px, 'f', 1);
        case Open:
          return QString::number(e.opening_px, 'f', 1);
        case Quality:
          return QString::number(e.quality, 'f', 3);
        case Failed: {  // the criteria, then how the search's refinement ended on the pair when pruned
          QString text = e.failed_count ? QString::fromStdString(e.reasons()) : QStringLiteral("stable");
          if (g.refinement.pruned)
            text += QStringLiteral("; ") + QString::fromStdString(g.refinement.reason());
          return text;
        }
        default:
          if (c >= FirstTerm && c < Failed)
            return QString::number(e.terms.*(kTermColumns[c - FirstTerm].value), 'f', 3);
      }
    }
    if (role == Qt::TextAlignmentRole && c >= A1 && c < Failed) return int(Qt::AlignRight | Qt::AlignVCenter);
    const bool bad = (c == A1 && failed(e, Criterion::Alpha1)) || (c == A2 && failed(e, Criterion::Alpha2)) ||
                     (c == B1 && failed(e, Criterion::Beta1)) || (c == B2 && failed(e, Criterion::Beta2)) ||
                     (c == G && failed(e, Criterion::Gamma)) ||
                     (c == Open && (failed(e, Criterion::OpeningMin) || failed(e, Criterion::OpeningMax))) ||
                     (c == Failed && e.failed_count > 0);
    if (role == Qt::ForegroundRole) {
      if (bad) return QColor(200, 0, 0);
      if (c == Failed) return QColor(0, 130, 0);
    }
    if (role == Qt::FontRole && (bad || idx.row() == selected)) {
      QFont f;
      f.setBold(true);
      return f;
    }
    return {};
  }

  void reset(std::shared_ptr<const FrameResult> f, int sel) {
    beginResetModel();
    frame = std::move(f);
    selected = sel;
    endResetModel();
  }
};

GraspTable::GraspTable(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  model_ = new GraspTableModel;
  model_->setParent(this);
  view_ = new QTableView(this);
  view_->setModel(model_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(20);
  view_->horizontalHeader()->setStretchLastSection(true);
  view_->setAlternatingRowColors(true);
  view_->setWordWrap(false);
  layout->addWidget(view_, 1);
  connect(view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& cur, const QModelIndex&) {
            if (!updating_ && cur.isValid()) emit graspSelected(cur.row());
          });
}

void GraspTable::setFrame(std::shared_ptr<const FrameResult> f, int selected_grasp) {
  updating_ = true;
  const GraspSearchResult* gs = f ? &f->left_search : nullptr;
  const int sel = selected_grasp >= 0 ? selected_grasp : (gs ? gs->selected : -1);
  model_->reset(f, gs ? gs->selected : -1);
  if (gs) {
    int stable = 0;
    for (const Grasp& g : gs->grasps) stable += g.eval.stable();
    status_->setText(
        tr("%1 grasps, %2 stable, %3 regions, %4 compatible pairs — %5")
            .arg(gs->grasps.size())
            .arg(stable)
            .arg(gs->regions.size())
            .arg(gs->pairs.size())
            .arg(QString::fromLatin1(name(gs->status)) +
                 (gs->message.empty() ? QString()
                                      : QStringLiteral(": ") + QString::fromStdString(gs->message))));
  } else {
    status_->setText(tr("no grasp search"));
  }
  if (sel >= 0 && sel < rowCount()) view_->selectRow(sel);
  if (view_->horizontalHeader()->sectionSize(0) < 40 && rowCount() > 0) view_->resizeColumnsToContents();
  updating_ = false;
}

void GraspTable::setSelectedGrasp(int index) {
  updating_ = true;
  if (index >= 0 && index < rowCount()) view_->selectRow(index);
  updating_ = false;
}

int GraspTable::rowCount() const { return model_->rowCount(); }

QString GraspTable::toCsv() const {
  QString out =
      "rank,type,alpha1_deg,alpha2_deg,beta1_deg,beta2_deg,gamma_px,opening_px,quality,failed,p1_u,p1_v,p2_u,"
      "p2_v";
  for (const TermColumn& t : kTermColumns) out += QStringLiteral(",") + QString::fromLatin1(t.csv);
  out += "\n";
  if (!model_->grasps()) return out;
  int i = 0;
  for (const Grasp& g : *model_->grasps()) {
    const auto& e = g.eval;
    out += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9,\"%10\",%11,%12,%13,%14\n")
               .arg(i++)
               .arg(QString::fromLatin1(name(g.type)))
               .arg(e.alpha1_deg)
               .arg(e.alpha2_deg)
               .arg(e.beta1_deg)
               .arg(e.beta2_deg)
               .arg(e.gamma_px)
               .arg(e.opening_px)
               .arg(e.quality)
               .arg(QString::fromStdString(e.reasons()))
               .arg(g.p1_px.x)
               .arg(g.p1_px.y)
               .arg(g.p2_px.x)
               .arg(g.p2_px.y)
               .chopped(1);
    for (const TermColumn& t : kTermColumns) out += QStringLiteral(",%1").arg(e.terms.*(t.value));
    out += "\n";
  }
  return out;
}

}  // namespace gw::widgets
