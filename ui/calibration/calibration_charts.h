#pragma once
// What the calibration wizards draw: a bar chart of residuals (per view, per laser step) with
// bad bars in red and named, a picture with the target's detected pits over it, and the
// coverage map of the picture's cells that hold a pit of some accepted view.

#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <QWidget>

namespace colorscan::ui {

// The style of a message that says what went wrong or what is bad.
inline constexpr char kBadTextStyle[] = "color: #c00000;";

// A picture of size `picture` fitted into `area`, keeping its aspect ratio, centred.
QRectF FittedRect(QSizeF picture, const QRectF& area);

struct ChartBar {
  QString name;
  double value = 0;
  bool flagged = false;  // drawn red
};

class ResidualChart : public QWidget {
  Q_OBJECT

 public:
  explicit ResidualChart(QWidget* parent = nullptr);
  // `unit` labels the axis ("px", "mm").
  void SetBars(const QVector<ChartBar>& bars, const QString& unit);
  const QVector<ChartBar>& bars() const { return bars_; }
  QSize sizeHint() const override { return {420, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QVector<ChartBar> bars_;
  QString unit_;
};

// A target picture with its detection drawn over it: plane A's pits green, plane B's blue;
// a refused detection is framed in red with its reason.
class DetectionView : public QWidget {
  Q_OBJECT

 public:
  explicit DetectionView(QWidget* parent = nullptr);
  void Show(const QImage& picture, const QVector<QPointF>& pits_px, const QVector<bool>& on_plane_a, bool accepted,
            const QString& reason);
  // The drawing at `size` (what paintEvent shows; tests read it).
  QImage Render(QSize size) const;
  QSize sizeHint() const override { return {480, 380}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage picture_;
  QVector<QPointF> pits_;
  QVector<bool> on_plane_a_;
  bool accepted_ = false;
  QString reason_;
};

// cells x cells cells over the picture; a cell holding a pit of an accepted view is filled.
class CoverageMap : public QWidget {
  Q_OBJECT

 public:
  explicit CoverageMap(QWidget* parent = nullptr);
  void SetPictureSize(QSize size) { picture_size_ = size; }
  void SetPits(const QVector<QPointF>& pits_px);
  int covered_cells() const;
  QSize sizeHint() const override { return {160, 128}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  static constexpr int kCells = 8;  // as core's CameraCalibrationOptions::coverage_cells
  QSize picture_size_{1, 1};
  QVector<bool> covered_ = QVector<bool>(kCells * kCells, false);
};

}  // namespace colorscan::ui
