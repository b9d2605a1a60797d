#include "ui/viewport/cloud_view.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "core/common/errors.h"
#include "ui/viewport/point_picking.h"
#include "ui/viewport/shading.h"

namespace colorscan::ui {
namespace {

constexpr float kMinPointSizePx = 1.0f;
constexpr float kMaxPointSizePx = 64.0f;
constexpr std::size_t kMinPointsPerPass = 1000;

// VTK reads past the end of its arrays on a bad index, so the cloud's contract (each optional
// attribute empty or one per point, faces index existing points) is checked before the copy.
void CheckCloud(const core::PointCloud& cloud, const std::vector<std::uint16_t>& frames) {
  const std::size_t n = cloud.size();
  auto check_size = [n](std::size_t size, const char* what) {
    if (size != 0 && size != n) {
      throw core::InputError("the point cloud has " + std::to_string(n) + " points but " +
                             std::to_string(size) + " " + what);
    }
  };
  check_size(cloud.colors.size(), "colors");
  check_size(cloud.normals.size(), "normals");
  check_size(cloud.curvature.size(), "curvatures");
  check_size(frames.size(), "frame numbers");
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

// The drawing order: random for a plain cloud, so that every pass is a uniform sample of the
// whole shape; the file's order for a mesh, whose faces index it (a mesh is one pass).
std::vector<std::size_t> DrawingOrder(const core::PointCloud& cloud) {
  std::vector<std::size_t> order(cloud.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!cloud.has_faces()) {
    std::mt19937 random(20261212u);  // fixed: the same cloud always draws the same way
    std::shuffle(order.begin(), order.end(), random);
  }
  return order;
}

}  // namespace

bool CloudStyle::IsValid(std::string* why) const {
  if (!(point_size_px >= kMinPointSizePx && point_size_px <= kMaxPointSizePx)) {
    if (why) *why = "point_size_px must be in [1, 64], got " + std::to_string(point_size_px);
    return false;
  }
  return true;
}

// One pass: a share of the points (order[begin, end)) in its own actor.
struct Pass {
  std::size_t begin = 0, end = 0;
  vtkNew<vtkPolyData> poly_data;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkSmartPointer<vtkCellArray> vertices;
  vtkSmartPointer<vtkCellArray> triangles;
};

// A cloud in the drawing order, cut into passes, with VTK's arrays built: everything that
// takes time with millions of points, and needs no GL context, so it can be made on any thread.
struct PreparedCloud {
  core::PointCloud cloud;
  std::vector<std::uint16_t> frame_of_point;
  std::vector<std::size_t> order;
  std::vector<std::unique_ptr<Pass>> passes;
  Shading shading = Shading::kColor;  // of the colors in the passes
  bool fit_camera = true;
};

namespace {

void BuildPass(const PreparedCloud& prepared, Pass& pass) {
  const std::size_t n = pass.end - pass.begin;
  vtkNew<vtkFloatArray> positions;
  positions->SetName("positions_mm");
  positions->SetNumberOfComponents(3);
  positions->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* out = positions->GetPointer(0);
  for (std::size_t i = pass.begin; i < pass.end; ++i) {
    const Eigen::Vector3f& p = prepared.cloud.positions_mm[prepared.order[i]];
    *out++ = p.x();
    *out++ = p.y();
    *out++ = p.z();
  }
  vtkNew<vtkPoints> points;
  points->SetData(positions);
  pass.poly_data->SetPoints(points);
  pass.vertices = MakeVertexCells(n);
  pass.triangles = prepared.cloud.has_faces() ? MakeTriangleCells(prepared.cloud.faces) : nullptr;
  pass.mapper->SetInputData(pass.poly_data);
  // The colors are measured RGB: use them as they are, not through a lookup table.
  pass.mapper->SetColorModeToDirectScalars();
  pass.mapper->SetScalarModeToUsePointData();
  pass.actor->SetMapper(pass.mapper);
  // Surfaces need shading to show their shape; bare points keep their measured color.
  pass.actor->GetProperty()->SetLighting(prepared.cloud.has_faces());
}

void FillColors(PreparedCloud& prepared, Shading shading) {
  prepared.shading = shading;
  const std::vector<core::Rgb8> colors = ShadePoints(prepared.cloud, prepared.frame_of_point, shading);
  for (const auto& pass : prepared.passes) {
    vtkNew<vtkUnsignedCharArray> array;
    array->SetName("rgb");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(pass->end - pass->begin));
    unsigned char* out = array->GetPointer(0);
    for (std::size_t i = pass->begin; i < pass->end; ++i) {
      const core::Rgb8& rgb = colors[prepared.order[i]];
      *out++ = rgb[0];
      *out++ = rgb[1];
      *out++ = rgb[2];
    }
    pass->poly_data->GetPointData()->SetScalars(array);
  }
}

}  // namespace

std::shared_ptr<PreparedCloud> PrepareCloud(core::PointCloud cloud, ShowOptions options,
                                            CloudViewOptions view_options, Shading shading) {
  CheckCloud(cloud, options.frame_of_point);
  auto prepared = std::make_shared<PreparedCloud>();
  prepared->cloud = std::move(cloud);
  prepared->frame_of_point = std::move(options.frame_of_point);
  prepared->fit_camera = options.fit_camera;
  prepared->order = DrawingOrder(prepared->cloud);
  const std::size_t n = prepared->cloud.size();
  const std::size_t per_pass = prepared->cloud.has_faces() ? std::max<std::size_t>(n, 1)
                                                           : std::max(view_options.points_per_pass, kMinPointsPerPass);
  for (std::size_t begin = 0; begin < n; begin += per_pass) {
    auto pass = std::make_unique<Pass>();
    pass->begin = begin;
    pass->end = std::min(n, begin + per_pass);
    BuildPass(*prepared, *pass);
    prepared->passes.push_back(std::move(pass));
  }
  FillColors(*prepared, shading);
  return prepared;
}

struct CloudView::Impl {
  void ApplyStyle();
  void ApplyClip();
  void RemoveActors();

  VtkViewport* viewport = nullptr;
  CloudViewOptions options;
  std::shared_ptr<PreparedCloud> shown = std::make_shared<PreparedCloud>();
  vtkNew<vtkCellArray> no_cells;
  CloudStyle style;
  ClipBox clip;
};

void CloudView::Impl::RemoveActors() {
  for (const auto& pass : shown->passes) viewport->renderer()->RemoveActor(pass->actor);
}

void CloudView::Impl::ApplyStyle() {
  for (const auto& pass : shown->passes) {
    pass->poly_data->SetVerts(style.show_points ? pass->vertices.Get() : no_cells.Get());
    pass->poly_data->SetPolys(style.show_faces && pass->triangles ? pass->triangles.Get()
                                                                  : no_cells.Get());
    // VTK's point size is in framebuffer pixels, the style's in device-independent ones.
    pass->actor->GetProperty()->SetPointSize(
        static_cast<float>(style.point_size_px * viewport->devicePixelRatioF()));
  }
  viewport->RedrawAll();
}

// Six planes whose normals point into the box: VTK's mapper keeps what lies in front of
// every clipping plane.
void CloudView::Impl::ApplyClip() {
  for (const auto& pass : shown->passes) {
    pass->mapper->RemoveAllClippingPlanes();
    if (!clip.enabled) continue;
    for (int axis = 0; axis < 3; ++axis) {
      for (const int side : {0, 1}) {
        vtkNew<vtkPlane> plane;
        double origin[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
        origin[axis] = side == 0 ? clip.box_mm.min()[axis] : clip.box_mm.max()[axis];
        normal[axis] = side == 0 ? 1.0 : -1.0;
        plane->SetOrigin(origin);
        plane->SetNormal(normal);
        pass->mapper->AddClippingPlane(plane);
      }
    }
  }
  viewport->RedrawAll();
}

CloudView::CloudView(VtkViewport* viewport, CloudViewOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (options.points_per_pass < kMinPointsPerPass) {
    throw core::InputError("CloudViewOptions.points_per_pass must be at least 1000, got " +
                           std::to_string(options.points_per_pass));
  }
  impl_->viewport = viewport;
  impl_->options = options;
  viewport->SetProgressiveLayer(this);
}

CloudView::~CloudView() {
  impl_->viewport->SetProgressiveLayer(nullptr);
  impl_->RemoveActors();
}

const CloudViewOptions& CloudView::options() const { return impl_->options; }

void CloudView::Show(const core::PointCloud& cloud) { Show(cloud, ShowOptions{}); }

void CloudView::Show(const core::PointCloud& cloud, ShowOptions options) {
  Show(PrepareCloud(cloud, std::move(options), impl_->options, impl_->style.shading));
}

void CloudView::Show(std::shared_ptr<PreparedCloud> prepared) {
  if (!prepared) throw core::InputError("CloudView::Show: no prepared cloud");
  if (prepared->shading != impl_->style.shading) FillColors(*prepared, impl_->style.shading);
  impl_->RemoveActors();
  impl_->shown = std::move(prepared);
  for (const auto& pass : impl_->shown->passes) impl_->viewport->renderer()->AddActor(pass->actor);
  impl_->ApplyClip();
  impl_->ApplyStyle();
  if (impl_->shown->fit_camera) impl_->viewport->ResetCamera();
}

void CloudView::Clear() { Show(core::PointCloud{}, ShowOptions{.fit_camera = false}); }

void CloudView::SetStyle(const CloudStyle& style) {
  std::string why;
  if (!style.IsValid(&why)) throw core::InputError("cloud style: " + why);
  const bool recolor = style.shading != impl_->style.shading;
  impl_->style = style;
  if (recolor) FillColors(*impl_->shown, style.shading);
  impl_->ApplyStyle();
}

const CloudStyle& CloudView::style() const { return impl_->style; }

bool CloudView::HasShading(Shading shading) const {
  return CanShade(impl_->shown->cloud, impl_->shown->frame_of_point, shading);
}

void CloudView::SetClipBox(const ClipBox& clip) {
  if (clip.enabled && (clip.box_mm.isEmpty() || clip.box_mm.volume() <= 0)) {
    throw core::InputError("clipping box: its minimum must be below its maximum on every axis");
  }
  impl_->clip = clip;
  impl_->ApplyClip();
}

const ClipBox& CloudView::clip_box() const { return impl_->clip; }

namespace {

// The view's camera as a PickQuery (device pixels).
PickQuery QueryFor(const VtkViewport& viewport, const ClipBox& clip_box) {
  const double ratio = viewport.devicePixelRatioF();
  PickQuery query;
  query.width_px = std::max(1, qRound(viewport.width() * ratio));
  query.height_px = std::max(1, qRound(viewport.height() * ratio));
  if (clip_box.enabled) query.clip = clip_box.box_mm;
  vtkCamera* camera = viewport.renderer()->GetActiveCamera();
  const double aspect = static_cast<double>(query.width_px) / query.height_px;
  vtkMatrix4x4* matrix = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) query.clip_from_world(r, c) = matrix->GetElement(r, c);
  }
  return query;
}

}  // namespace

std::optional<std::size_t> CloudView::PickPoint(QPointF position, double radius_px) const {
  const double ratio = impl_->viewport->devicePixelRatioF();
  PickQuery query = QueryFor(*impl_->viewport, impl_->clip);
  query.click_px = Eigen::Vector2d(position.x() * ratio, position.y() * ratio);
  query.radius_px = radius_px * ratio;
  return PickNearestPoint(impl_->shown->cloud.positions_mm, query);
}

std::vector<bool> CloudView::PointsInside(const std::vector<QPointF>& polygon) const {
  const double ratio = impl_->viewport->devicePixelRatioF();
  std::vector<Eigen::Vector2d> polygon_px;
  for (const QPointF& p : polygon) polygon_px.emplace_back(p.x() * ratio, p.y() * ratio);
  return PointsInsidePolygon(impl_->shown->cloud.positions_mm, QueryFor(*impl_->viewport, impl_->clip),
                             polygon_px);
}

const core::PointCloud& CloudView::cloud() const { return impl_->shown->cloud; }

const std::vector<std::uint16_t>& CloudView::frame_of_point() const {
  return impl_->shown->frame_of_point;
}

Eigen::AlignedBox3f CloudView::bounds_mm() const {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& p : impl_->shown->cloud.positions_mm) box.extend(p);
  return box;
}

std::size_t CloudView::point_count() const { return impl_->shown->cloud.size(); }

std::size_t CloudView::face_count() const { return impl_->shown->cloud.faces.size(); }

int CloudView::PassCount() const { return static_cast<int>(impl_->shown->passes.size()); }

void CloudView::ShowPass(int pass) {
  for (std::size_t i = 0; i < impl_->shown->passes.size(); ++i) {
    const bool visible = pass == kAllPasses || static_cast<int>(i) == pass;
    impl_->shown->passes[i]->actor->SetVisibility(visible ? 1 : 0);
  }
}

}  // namespace colorscan::ui
