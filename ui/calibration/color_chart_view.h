#pragma once
// A picture of the color chart with what was found drawn over it: every patch's outline (a
// dark line under a light one, so it shows on any patch color), measured patches in green,
// patches left out (clipped, say) in red; a refused capture is framed in red with its reason.

#include <QImage>
#include <QWidget>

#include "ui/rig/color_session.h"

namespace colorscan::ui {

class ColorChartView : public QWidget {
  Q_OBJECT

 public:
  explicit ColorChartView(QWidget* parent = nullptr);
  void Show(const ColorReview& review);
  void Clear();
  // The drawing at `size` (what paintEvent shows; tests read it).
  QImage Render(QSize size) const;
  QSize sizeHint() const override { return {480, 380}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  ColorReview review_;
};

}  // namespace colorscan::ui
