#include "ui/viewport/cloud_view.h"

#include <numeric>
#include <vector>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "core/common/errors.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

constexpr float kMinPointSizePx = 1.0f;
constexpr float kMaxPointSizePx = 64.0f;

// VTK reads past the end of its arrays on a bad index, so the cloud's contract (each optional
// attribute empty or one per point, faces index existing points) is checked before the copy.
void CheckCloud(const core::PointCloud& cloud) {
  const std::size_t n = cloud.size();
  auto check_size = [n](std::size_t size, const char* what) {
    if (size != 0 && size != n) {
      throw core::InputError("the point cloud has " + std::to_string(n) + " points but " +
                             std::to_string(size) + " " + what);
    }
  };
  check_size(cloud.colors.size(), "colors");
  check_size(cloud.normals.size(), "normals");
  for (std::size_t f = 0; f < cloud.faces.size(); ++f) {
    for (const std::int32_t index : cloud.faces[f]) {
      if (index < 0 || static_cast<std::size_t>(index) >= n) {
        throw core::InputError("face " + std::to_string(f) + " refers to point " +
                               std::to_string(index) + " but the cloud has " +
                               std::to_string(n) + " points");
      }
    }
  }
}

// Three floats per point, in the layout VTK wants (x0 y0 z0 x1 ...).
vtkSmartPointer<vtkFloatArray> MakeVectorArray(const std::vector<Eigen::Vector3f>& vectors,
                                               const char* name) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(vectors.size()));
  float* out = array->GetPointer(0);
  for (const Eigen::Vector3f& v : vectors) {
    *out++ = v.x();
    *out++ = v.y();
    *out++ = v.z();
  }
  return array;
}

vtkSmartPointer<vtkUnsignedCharArray> MakeColorArray(const std::vector<core::Rgb8>& colors) {
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName("rgb");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(colors.size()));
  unsigned char* out = array->GetPointer(0);
  for (const core::Rgb8& rgb : colors) {
    *out++ = rgb[0];
    *out++ = rgb[1];
    *out++ = rgb[2];
  }
  return array;
}

// One vertex cell per point: vtkPolyDataMapper draws only cells, never bare points.
vtkSmartPointer<vtkCellArray> MakeVertexCells(std::size_t point_count) {
  vtkNew<vtkIdTypeArray> ids;
  ids->SetNumberOfTuples(static_cast<vtkIdType>(point_count));
  std::iota(ids->GetPointer(0), ids->GetPointer(0) + point_count, vtkIdType{0});
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(1, ids);
  return cells;
}

vtkSmartPointer<vtkCellArray> MakeTriangleCells(
    const std::vector<std::array<std::int32_t, 3>>& faces) {
  vtkNew<vtkIdTypeArray> ids;
  ids->SetNumberOfTuples(static_cast<vtkIdType>(3 * faces.size()));
  vtkIdType* out = ids->GetPointer(0);
  for (const auto& face : faces) {
    for (const std::int32_t index : face) *out++ = index;
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(3, ids);
  return cells;
}

}  // namespace

bool CloudStyle::IsValid(std::string* why) const {
  if (!(point_size_px >= kMinPointSizePx && point_size_px <= kMaxPointSizePx)) {
    if (why) *why = "point_size_px must be in [1, 64], got " + std::to_string(point_size_px);
    return false;
  }
  return true;
}

struct CloudView::Impl {
  void ApplyStyle();

  VtkViewport* viewport = nullptr;
  vtkNew<vtkPolyData> poly_data;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  // Kept beside the poly data so the style can switch points and faces on and off
  // without rebuilding them.
  vtkSmartPointer<vtkCellArray> vertices;
  vtkSmartPointer<vtkCellArray> triangles;
  vtkNew<vtkCellArray> no_cells;
  CloudStyle style;
  std::size_t point_count = 0;
  std::size_t face_count = 0;
};

void CloudView::Impl::ApplyStyle() {
  poly_data->SetVerts(style.show_points && vertices ? vertices.Get() : no_cells.Get());
  poly_data->SetPolys(style.show_faces && triangles ? triangles.Get() : no_cells.Get());
  // VTK's point size is in framebuffer pixels, the style's in device-independent ones.
  actor->GetProperty()->SetPointSize(
      static_cast<float>(style.point_size_px * viewport->devicePixelRatioF()));
  viewport->update();
}

CloudView::CloudView(VtkViewport* viewport) : impl_(std::make_unique<Impl>()) {
  impl_->viewport = viewport;
  impl_->mapper->SetInputData(impl_->poly_data);
  // The colors are measured RGB: use them as they are, not through a lookup table.
  impl_->mapper->SetColorModeToDirectScalars();
  impl_->mapper->SetScalarModeToUsePointData();
  impl_->actor->SetMapper(impl_->mapper);
  impl_->actor->GetProperty()->SetColor(0.85, 0.85, 0.85);  // for clouds without colors
  viewport->renderer()->AddActor(impl_->actor);
  impl_->ApplyStyle();
}

CloudView::~CloudView() { impl_->viewport->renderer()->RemoveActor(impl_->actor); }

void CloudView::Show(const core::PointCloud& cloud) {
  CheckCloud(cloud);
  vtkPolyData& poly = *impl_->poly_data;
  poly.Initialize();
  vtkNew<vtkPoints> points;
  points->SetData(MakeVectorArray(cloud.positions_mm, "positions_mm"));
  poly.SetPoints(points);
  if (cloud.has_colors()) poly.GetPointData()->SetScalars(MakeColorArray(cloud.colors));
  if (cloud.has_normals()) poly.GetPointData()->SetNormals(MakeVectorArray(cloud.normals, "normals"));
  impl_->vertices = MakeVertexCells(cloud.size());
  impl_->triangles = cloud.has_faces() ? MakeTriangleCells(cloud.faces) : nullptr;
  impl_->point_count = cloud.size();
  impl_->face_count = cloud.faces.size();

  impl_->mapper->SetScalarVisibility(cloud.has_colors());
  // Surfaces need shading to show their shape; bare points keep their measured color.
  impl_->actor->GetProperty()->SetLighting(cloud.has_faces());
  impl_->ApplyStyle();
  impl_->viewport->ResetCamera();
}

void CloudView::Clear() {
  impl_->poly_data->Initialize();
  impl_->vertices = nullptr;
  impl_->triangles = nullptr;
  impl_->point_count = 0;
  impl_->face_count = 0;
  impl_->ApplyStyle();
}

void CloudView::SetStyle(const CloudStyle& style) {
  std::string why;
  if (!style.IsValid(&why)) throw core::InputError("cloud style: " + why);
  impl_->style = style;
  impl_->ApplyStyle();
}

const CloudStyle& CloudView::style() const { return impl_->style; }

std::size_t CloudView::point_count() const { return impl_->point_count; }

std::size_t CloudView::face_count() const { return impl_->face_count; }

}  // namespace colorscan::ui
