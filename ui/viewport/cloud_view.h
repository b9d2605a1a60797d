#pragma once
// Shows one colored point cloud (or a cloud with triangles) in a VtkViewport.
//
// The cloud is copied into VTK's data structures: positions as float xyz in mm, the colors
// as RGB uchar used directly (not through a lookup table), one vertex cell per point so that
// VTK's mapper draws every point, and the triangles when the cloud has faces.
//
// A big cloud without faces is drawn progressively (ProgressiveLayer): its points are put in
// a random order and cut into passes of at most points_per_pass points, so pass 0 is a
// uniform sample of the whole shape (the level of detail while the camera moves) and the
// others fill it in while the camera rests.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <QPointF>

#include "core/geometry/point_cloud.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {

// What a point's drawn color shows.
enum class Shading {
  kColor,      // the measured color (grey when the cloud has none)
  kNormal,     // the normal's direction, (n + 1) / 2 as RGB; needs normals
  kCurvature,  // blue (flat) to red (curved), scaled to the cloud's 95th percentile
  kFrame,      // one color per frame of a project, to tell frames apart
};

struct CloudStyle {
  // Side of a drawn point, in device-independent screen pixels (so the same on a
  // high-DPI screen). Range 1..64.
  float point_size_px = 3.0f;
  // Draw every point as a square (the vertex cells).
  bool show_points = true;
  // Draw the triangles, when the cloud has faces.
  bool show_faces = true;
  Shading shading = Shading::kColor;

  // False, with the reason in *why, when a field is out of range.
  bool IsValid(std::string* why) const;
};

// Only points inside the box are drawn and can be picked (world coordinates, mm).
struct ClipBox {
  bool enabled = false;
  Eigen::AlignedBox3f box_mm;
};

struct CloudViewOptions {
  // Largest pass of a progressive cloud, in points. Under Mesa's llvmpipe one pass of 200 000
  // points renders in about 60 ms at 1024 x 768 (docs/BENCHMARKS.md). >= 1000.
  std::size_t points_per_pass = 200000;
};

struct ShowOptions {
  // Fit the camera to the new cloud (off for a cloud that grows live during a scan).
  bool fit_camera = true;
  // Empty, or which frame each point comes from (for Shading::kFrame).
  std::vector<std::uint16_t> frame_of_point;
};

// A cloud made ready for a CloudView (drawing order, passes, VTK's arrays): the slow part of
// showing millions of points, which needs no GL context and so is done off the GUI thread.
struct PreparedCloud;

// Thread-safe (touches no view). Throws core::InputError when an attribute's size or a face's
// index does not match the points. `shading`: the colors to prepare (a view with another
// shading recolors when it shows the cloud).
std::shared_ptr<PreparedCloud> PrepareCloud(core::PointCloud cloud, ShowOptions options,
                                            CloudViewOptions view_options, Shading shading);

class CloudView : public ProgressiveLayer {
 public:
  // Adds its (still empty) cloud to `viewport`'s scene. `viewport` must outlive the view.
  explicit CloudView(VtkViewport* viewport, CloudViewOptions options = {});
  ~CloudView() override;

  CloudView(const CloudView&) = delete;
  CloudView& operator=(const CloudView&) = delete;

  // Replaces the shown cloud (and fits the camera to it unless told not to).
  // Throws core::InputError when an attribute's size or a face's index does not match the
  // points (nothing is changed then).
  void Show(const core::PointCloud& cloud);
  void Show(const core::PointCloud& cloud, ShowOptions options);
  // Shows a cloud PrepareCloud made (quick: the actors are swapped in).
  void Show(std::shared_ptr<PreparedCloud> prepared);
  void Clear();
  const CloudViewOptions& options() const;

  // Throws core::InputError when !style.IsValid(). A shading the cloud cannot show (normals
  // without normals) falls back to kColor; HasShading tells beforehand.
  void SetStyle(const CloudStyle& style);
  const CloudStyle& style() const;
  bool HasShading(Shading shading) const;

  // Throws core::InputError for an enabled box that is empty.
  void SetClipBox(const ClipBox& clip);
  const ClipBox& clip_box() const;

  // The point drawn nearest to the viewer within radius_px (device-independent pixels) of
  // `position` (widget coordinates, device-independent, origin top left); nullopt when none.
  std::optional<std::size_t> PickPoint(QPointF position, double radius_px = 6.0) const;

  // Which points of cloud() the closed polygon (widget coordinates, device-independent)
  // encloses on screen (only points inside the clipping box count).
  std::vector<bool> PointsInside(const std::vector<QPointF>& polygon) const;

  // The shown cloud, in its original order, and where it lies.
  const core::PointCloud& cloud() const;
  const std::vector<std::uint16_t>& frame_of_point() const;
  Eigen::AlignedBox3f bounds_mm() const;

  std::size_t point_count() const;
  std::size_t face_count() const;

  // ProgressiveLayer
  int PassCount() const override;
  void ShowPass(int pass) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::ui
