#pragma once
// The live camera view: the latest picture scaled to fit, the extracted laser line drawn over
// a laser picture (green crosses at the sub-pixel centres), saturated pixels in magenta, and
// a caption saying what the picture is.

#include <QWidget>

#include "ui/rig/live_picture.h"

class QLabel;

namespace colorscan::ui {

class PictureCanvas;

class CameraViewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CameraViewPanel(QWidget* parent = nullptr);

  void ShowPicture(const LivePicture& picture);
  const LivePicture& picture() const { return picture_; }
  QString caption() const;
  // The view as drawn (picture, line, saturation), for tests and screenshots.
  QImage Render(QSize size) const;

 private:
  LivePicture picture_;
  PictureCanvas* canvas_ = nullptr;
  QLabel* caption_ = nullptr;
};

}  // namespace colorscan::ui
