#pragma once
// Shows one colored point cloud (or a cloud with triangles) in a VtkViewport.
//
// The cloud is copied into VTK's data structures: positions as float xyz in mm, the colors
// as RGB uchar used directly (not through a lookup table), one vertex cell per point so that
// VTK's mapper draws every point, and the triangles when the cloud has faces.

#include <cstddef>
#include <memory>
#include <string>

#include "core/geometry/point_cloud.h"

namespace colorscan::ui {

class VtkViewport;

struct CloudStyle {
  // Side of a drawn point, in device-independent screen pixels (so the same on a
  // high-DPI screen). Range 1..64.
  float point_size_px = 3.0f;
  // Draw every point as a square (the vertex cells).
  bool show_points = true;
  // Draw the triangles, when the cloud has faces.
  bool show_faces = true;

  // False, with the reason in *why, when a field is out of range.
  bool IsValid(std::string* why) const;
};

class CloudView {
 public:
  // Adds its (still empty) cloud to `viewport`'s scene. `viewport` must outlive the view.
  explicit CloudView(VtkViewport* viewport);
  ~CloudView();

  CloudView(const CloudView&) = delete;
  CloudView& operator=(const CloudView&) = delete;

  // Replaces the shown cloud and fits the camera to it.
  // Throws core::InputError when an attribute's size or a face's index does not match the
  // points (nothing is changed then).
  void Show(const core::PointCloud& cloud);
  void Clear();

  // Throws core::InputError when !style.IsValid().
  void SetStyle(const CloudStyle& style);
  const CloudStyle& style() const;

  std::size_t point_count() const;
  std::size_t face_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::ui
