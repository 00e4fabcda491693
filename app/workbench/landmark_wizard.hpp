#pragma once
// The offline landmark-calibration wizard (thesis 6.4.5, algorithm 6.1): the user
// shows the stereo head a rectangular template whose side nearest to the finger
// border is about the maximum finger opening; the wizard finds the template's
// corners in both images, picks the side nearest to the chosen border as the
// landmark segment p_ln1 p_ln2 (target/landmark_learning.hpp), shows the result
// over the images with the reason when it fails, and on Finish makes the learned
// landmark one undoable edit of the Session (optionally also written, atomically,
// into a calibration file with the camera parameters).
//
// Pages: 1 images (the frame on screen or two image files) + border + depth;
// 2 result (corners, segment, distances, depth, length; Next only when learned);
// 3 apply (save to a calibration file or not).
#include <QWizard>
#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "target/landmark_learning.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;

namespace gw::widgets {
class ImageView;
}

namespace gw::app {

class Session;

class LandmarkWizard : public QWizard {
  Q_OBJECT
 public:
  LandmarkWizard(Session* session, QWidget* parent = nullptr);

  // --- for tests and scripting: the same as the page controls ---
  void setImageFiles(const QString& left, const QString& right);  ///< selects "image files"
  void useCurrentFrame();                                         ///< selects "the frame on screen"
  void setBorder(ImageBorder border);
  void setKnownDepth(std::optional<double> depth_m);
  void setSaveTo(const QString& calibration_path);  ///< empty = do not save a file
  /// Runs algorithm 6.1 on the chosen images; false with errorText() when it fails.
  bool learn();
  const std::optional<LandmarkLearningResult>& result() const { return result_; }
  QString errorText() const { return error_; }
  /// Applies the learned landmark (undoable) and writes the file if asked; false on error.
  bool apply();

 protected:
  void initializePage(int id) override;
  bool validateCurrentPage() override;

 private:
  QWizardPage* buildImagesPage();
  QWizardPage* buildResultPage();
  QWizardPage* buildApplyPage();
  bool loadImages(cv::Mat& left, cv::Mat& right);
  StereoCalibration calibration(QString* from) const;
  void showResult();

  Session* session_;
  QRadioButton* from_frame_ = nullptr;
  QRadioButton* from_files_ = nullptr;
  QLineEdit* left_path_ = nullptr;
  QLineEdit* right_path_ = nullptr;
  QComboBox* border_ = nullptr;
  QCheckBox* depth_known_ = nullptr;
  QDoubleSpinBox* depth_m_ = nullptr;
  std::array<widgets::ImageView*, 2> views_{};
  QLabel* summary_ = nullptr;
  QCheckBox* save_ = nullptr;
  QLineEdit* save_path_ = nullptr;

  cv::Mat left_, right_;
  std::optional<LandmarkLearningResult> result_;
  QString error_;
  QString calibration_from_;
};

}  // namespace gw::app
