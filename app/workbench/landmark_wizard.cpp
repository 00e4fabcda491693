#include "landmark_wizard.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <functional>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "common/image_file.hpp"
#include "session.hpp"
#include "widgets/image_convert.hpp"
#include "widgets/image_view.hpp"
#include "widgets/overlay_build.hpp"

namespace gw::app {

namespace {

using widgets::toQt;
enum Page { kImages, kResult, kApply };

/// A page whose Next/Finish button is enabled by a predicate.
class CheckedPage : public QWizardPage {
 public:
  CheckedPage(QWidget* parent, std::function<bool()> complete)
      : QWizardPage(parent), complete_(std::move(complete)) {}
  bool isComplete() const override { return complete_() && QWizardPage::isComplete(); }

 private:
  std::function<bool()> complete_;
};

/// The template contour, its corners and the learned side, for one image.
std::vector<widgets::OverlayLayer> resultLayers(const LandmarkImageResult& r) {
  using widgets::OverlayShape;
  widgets::OverlayLayer L{QStringLiteral("landmark_learning"), QString(), {}};
  OverlayShape contour;
  contour.kind = OverlayShape::Kind::Polygon;
  contour.color = QColor(0, 230, 90);
  for (const auto& p : r.contour) contour.points << toQt(p);
  L.shapes.push_back(contour);
  OverlayShape corners;
  corners.kind = OverlayShape::Kind::Points;
  corners.color = QColor(255, 220, 0);
  corners.fill = QColor(255, 220, 0, 120);
  corners.radius_px = 5;
  for (const auto& p : r.corners) corners.points << toQt(p);
  L.shapes.push_back(corners);
  if (r.ok) {
    OverlayShape seg;
    seg.kind = OverlayShape::Kind::Segments;
    seg.color = QColor(255, 60, 200);
    seg.width_px = 4;
    seg.points = {toQt(r.endpoints[0]), toQt(r.endpoints[1])};
    L.shapes.push_back(seg);
    for (int i = 0; i < 2; ++i) {
      OverlayShape t;
      t.kind = OverlayShape::Kind::Text;
      t.color = Qt::white;
      t.points = {toQt(r.endpoints[static_cast<std::size_t>(i)])};
      t.text = i == 0 ? QStringLiteral("p_ln1") : QStringLiteral("p_ln2");
      L.shapes.push_back(t);
    }
  }
  return {L};
}

cv::Mat readGray(const QString& path, QString* error) {
  if (path.isEmpty()) {
    *error = QObject::tr("no image file chosen");
    return {};
  }
  if (!QFileInfo::exists(path)) {
    *error = QObject::tr("%1: no such file").arg(path);
    return {};
  }
  try {
    return readImageFile(path.toStdString(), ImageReadMode::Gray8);  // PNG, JPEG, ..., GIF
  } catch (const InputError& e) {
    *error = QString::fromStdString(e.what());  // "<path>: not a readable image (...)"
    return {};
  }
}
}  // namespace

LandmarkWizard::LandmarkWizard(Session* session, QWidget* parent) : QWizard(parent), session_(session) {
  setWindowTitle(tr("Landmark calibration"));
  setObjectName("landmarkWizard");
  setWizardStyle(QWizard::ClassicStyle);
  setPage(kImages, buildImagesPage());
  setPage(kResult, buildResultPage());
  setPage(kApply, buildApplyPage());
  resize(1000, 620);
}

QWizardPage* LandmarkWizard::buildImagesPage() {
  auto* page = new QWizardPage(this);
  page->setTitle(tr("Images of the rectangular template"));
  page->setSubTitle(
      tr("Place the template at the target depth so that its side nearest to the finger border is "
         "about the maximum finger opening (thesis 6.4.5, algorithm 6.1)."));
  auto* form = new QFormLayout(page);
  from_frame_ = new QRadioButton(tr("The stereo frame on screen"), page);
  from_files_ = new QRadioButton(tr("Two image files (left, right)"), page);
  const FramePtr f = session_->playback()->currentFrame();
  const bool have_frame = f && !f->left_gray.empty() && !f->right_gray.empty();
  from_frame_->setEnabled(have_frame);
  (have_frame ? from_frame_ : from_files_)->setChecked(true);
  form->addRow(from_frame_);
  form->addRow(from_files_);
  auto pathRow = [&](QLineEdit*& edit, const QString& label) {
    auto* row = new QHBoxLayout;
    edit = new QLineEdit(page);
    edit->setObjectName(label);
    auto* browse = new QPushButton(tr("Browse..."), page);
    connect(browse, &QPushButton::clicked, this, [this, edit] {
      const QString p =
          QFileDialog::getOpenFileName(this, tr("Template image"), edit->text(),
                                       tr("Images (*.png *.jpg *.jpeg *.bmp *.pgm *.tif *.tiff)"));
      if (!p.isEmpty()) {
        edit->setText(p);
        from_files_->setChecked(true);
      }
    });
    row->addWidget(edit);
    row->addWidget(browse);
    form->addRow(label == "left" ? tr("Left image:") : tr("Right image:"), row);
  };
  pathRow(left_path_, "left");
  pathRow(right_path_, "right");
  border_ = new QComboBox(page);
  for (ImageBorder b : {ImageBorder::Bottom, ImageBorder::Top, ImageBorder::Left, ImageBorder::Right})
    border_->addItem(QString::fromLatin1(toString(b)), static_cast<int>(b));
  border_->setToolTip(
      tr("The image border nearest to the fingers: the landmark is the template side closest to it"));
  form->addRow(tr("Finger border:"), border_);
  auto* depth_row = new QHBoxLayout;
  depth_known_ = new QCheckBox(tr("known"), page);
  depth_m_ = new QDoubleSpinBox(page);
  depth_m_->setRange(0.02, 5.0);
  depth_m_->setDecimals(3);
  depth_m_->setSingleStep(0.01);
  depth_m_->setSuffix(" m");
  depth_m_->setValue(0.40);
  depth_m_->setEnabled(false);
  connect(depth_known_, &QCheckBox::toggled, depth_m_, &QWidget::setEnabled);
  depth_row->addWidget(depth_known_);
  depth_row->addWidget(depth_m_);
  depth_row->addStretch();
  form->addRow(tr("Target depth Z:"), depth_row);
  form->addRow(new QLabel(tr("Unknown depth: the mean Z of the triangulated endpoints is used."), page));
  return page;
}

QWizardPage* LandmarkWizard::buildResultPage() {
  auto* page = new CheckedPage(this, [this] { return result_ && result_->ok; });
  page->setTitle(tr("Learned landmark segment"));
  page->setSubTitle(
      tr("Green: template contour, yellow: corners, magenta: the landmark segment p_ln1 p_ln2."));
  auto* v = new QVBoxLayout(page);
  auto* row = new QHBoxLayout;
  for (auto& view : views_) {
    view = new widgets::ImageView(page);
    view->setMinimumSize(320, 240);
    row->addWidget(view);
  }
  v->addLayout(row, 1);
  summary_ = new QLabel(page);
  summary_->setObjectName("landmarkSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(summary_);
  return page;
}

QWizardPage* LandmarkWizard::buildApplyPage() {
  auto* page = new QWizardPage(this);
  page->setTitle(tr("Apply"));
  page->setSubTitle(
      tr("Finish makes the learned landmark the one the target generator uses (Edit > Undo takes it "
         "back); it is saved with the session."));
  auto* form = new QFormLayout(page);
  save_ = new QCheckBox(tr("Also write the calibration with this landmark to a file"), page);
  form->addRow(save_);
  auto* row = new QHBoxLayout;
  save_path_ = new QLineEdit(page);
  save_path_->setEnabled(false);
  auto* browse = new QPushButton(tr("Browse..."), page);
  browse->setEnabled(false);
  connect(save_, &QCheckBox::toggled, save_path_, &QWidget::setEnabled);
  connect(save_, &QCheckBox::toggled, browse, &QWidget::setEnabled);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Calibration file"), save_path_->text(), tr("JSON (*.json)"));
    if (!p.isEmpty()) save_path_->setText(p);
  });
  row->addWidget(save_path_);
  row->addWidget(browse);
  form->addRow(tr("File:"), row);
  return page;
}

void LandmarkWizard::setImageFiles(const QString& left, const QString& right) {
  left_path_->setText(left);
  right_path_->setText(right);
  from_files_->setChecked(true);
}

void LandmarkWizard::useCurrentFrame() { from_frame_->setChecked(true); }

void LandmarkWizard::setBorder(ImageBorder border) {
  border_->setCurrentIndex(border_->findData(static_cast<int>(border)));
}

void LandmarkWizard::setKnownDepth(std::optional<double> depth_m) {
  depth_known_->setChecked(depth_m.has_value());
  if (depth_m) depth_m_->setValue(*depth_m);
}

void LandmarkWizard::setSaveTo(const QString& path) {
  save_->setChecked(!path.isEmpty());
  save_path_->setText(path);
}

bool LandmarkWizard::loadImages(cv::Mat& left, cv::Mat& right) {
  error_.clear();
  if (from_frame_->isChecked()) {
    const FramePtr f = session_->playback()->currentFrame();
    if (!f || f->left_gray.empty() || f->right_gray.empty()) {
      error_ = tr("the frame on screen is not a stereo pair: choose two image files");
      return false;
    }
    left = f->left_gray;
    right = f->right_gray;
    return true;
  }
  left = readGray(left_path_->text(), &error_);
  if (left.empty()) return false;
  right = readGray(right_path_->text(), &error_);
  if (right.empty()) return false;
  if (left.size() != right.size()) {
    error_ = tr("the left and right images differ in size (%1x%2 and %3x%4)")
                 .arg(left.cols)
                 .arg(left.rows)
                 .arg(right.cols)
                 .arg(right.rows);
    return false;
  }
  return true;
}

StereoCalibration LandmarkWizard::calibration(QString* from) const {
  if (const std::optional<StereoCalibration> c = session_->effectiveCalibration()) {
    *from =
        session_->document()->calibration() ? tr("the loaded calibration") : tr("the source's stereo head");
    return *c;
  }
  *from = tr("the default head (640x480, f 800 px, baseline 0.12 m): load a calibration for a real head");
  return StereoCalibration::symmetric(CameraIntrinsics{}, 0.12, 0.1);
}

bool LandmarkWizard::learn() {
  result_.reset();
  if (!loadImages(left_, right_)) return false;
  try {
    const StereoCalibration calib = calibration(&calibration_from_);
    std::optional<double> depth;
    if (depth_known_->isChecked()) depth = depth_m_->value();
    const auto border = static_cast<ImageBorder>(border_->currentData().toInt());
    result_ = learnLandmark(left_, right_, border, calib, depth);
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    return false;
  }
  if (!result_->ok) error_ = tr("cannot learn the landmark: %1").arg(QString::fromStdString(result_->reason));
  return result_->ok;
}

void LandmarkWizard::showResult() {
  const cv::Mat imgs[2] = {left_, right_};
  for (int c = 0; c < 2; ++c) {
    views_[static_cast<std::size_t>(c)]->setImage(widgets::toQImage(imgs[c]));
    views_[static_cast<std::size_t>(c)]->setLayers(
        result_ ? resultLayers(result_->images[static_cast<std::size_t>(c)])
                : std::vector<widgets::OverlayLayer>{});
    views_[static_cast<std::size_t>(c)]->setLayerVisible("landmark_learning", true);
  }
  if (!result_ || !result_->ok) {
    summary_->setText(QStringLiteral("<b style='color:#c00'>%1</b>").arg(error_.toHtmlEscaped()));
    return;
  }
  const LandmarkSegment& lm = result_->landmark;
  QString text = tr("Calibration: %1.<br>").arg(calibration_from_.toHtmlEscaped());
  const char* cam[2] = {"left", "right"};
  for (int c = 0; c < 2; ++c) {
    const auto& im = result_->images[static_cast<std::size_t>(c)];
    text += tr("%1: %2 corners, p_ln1 (%3, %4) px, p_ln2 (%5, %6) px, %7 px from the %8 border<br>")
                .arg(cam[c])
                .arg(im.corners.size())
                .arg(lm.p_px[c][0].x, 0, 'f', 1)
                .arg(lm.p_px[c][0].y, 0, 'f', 1)
                .arg(lm.p_px[c][1].x, 0, 'f', 1)
                .arg(lm.p_px[c][1].y, 0, 'f', 1)
                .arg(im.side_distance_px, 0, 'f', 1)
                .arg(QString::fromLatin1(toString(lm.border)));
  }
  text += tr("Depth Z: %1 m (left), %2 m (right) %3; landmark length d_ln12 = %4 mm.")
              .arg(lm.depth_m[0], 0, 'f', 4)
              .arg(lm.depth_m[1], 0, 'f', 4)
              .arg(depth_known_->isChecked() ? tr("(given)") : tr("(triangulated)"))
              .arg(result_->length_m * 1000, 0, 'f', 1);
  summary_->setText(text);
}

void LandmarkWizard::initializePage(int id) {
  if (id == kResult) {
    learn();
    showResult();
    emit page(kResult)->completeChanged();
  }
  QWizard::initializePage(id);
}

bool LandmarkWizard::validateCurrentPage() {
  if (currentId() == kResult) return result_ && result_->ok;  // nothing to apply: Back to change the images
  if (currentId() == kApply) return apply();
  return QWizard::validateCurrentPage();
}

bool LandmarkWizard::apply() {
  if (!result_ || !result_->ok) {
    error_ = tr("no landmark learned");
    return false;
  }
  if (save_->isChecked()) {
    const QString path = save_path_->text();
    if (path.isEmpty()) {
      error_ = tr("choose the calibration file to write");
      summary_->setText(error_);
      return false;
    }
    try {
      QString from;
      saveCalibrationWithLandmark(calibration(&from), result_->landmark, path.toStdString());
      session_->log(gw::LogLevel::Info, tr("calibration with the landmark written to %1").arg(path));
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
      session_->log(gw::LogLevel::Error, error_);
      return false;
    }
  }
  return session_->editLandmark(landmarkToJson(result_->landmark), tr("Learn landmark"));
}

}  // namespace gw::app
