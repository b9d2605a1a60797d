#include "ui/viewport/scene_overlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {

struct SceneOverlay::Impl {
  explicit Impl(VtkViewport* v);
  ~Impl();

  VtkViewport* viewport;
  vtkNew<vtkPolyData> markers;
  vtkNew<vtkPolyDataMapper> markers_mapper;
  vtkNew<vtkActor> markers_actor;
  vtkNew<vtkPolyData> box;
  vtkNew<vtkPolyDataMapper> box_mapper;
  vtkNew<vtkActor> box_actor;
};

SceneOverlay::Impl::Impl(VtkViewport* v) : viewport(v) {
  markers_mapper->SetInputData(markers);
  markers_mapper->ScalarVisibilityOff();
  markers_actor->SetMapper(markers_mapper);
  vtkProperty* marker_look = markers_actor->GetProperty();
  marker_look->SetColor(1.0, 0.85, 0.0);  // yellow: stands out on colored points
  marker_look->SetPointSize(static_cast<float>(11 * viewport->devicePixelRatioF()));
  marker_look->SetLineWidth(static_cast<float>(2 * viewport->devicePixelRatioF()));
  marker_look->SetLighting(false);
  markers_actor->PickableOff();
  box_mapper->SetInputData(box);
  box_actor->SetMapper(box_mapper);
  box_actor->GetProperty()->SetColor(0.3, 0.8, 1.0);
  box_actor->GetProperty()->SetLighting(false);
  box_actor->PickableOff();
  viewport->renderer()->AddActor(markers_actor);
  viewport->renderer()->AddActor(box_actor);
}

SceneOverlay::Impl::~Impl() {
  viewport->renderer()->RemoveActor(markers_actor);
  viewport->renderer()->RemoveActor(box_actor);
}

SceneOverlay::SceneOverlay(VtkViewport* viewport) : impl_(std::make_unique<Impl>(viewport)) {}

SceneOverlay::~SceneOverlay() = default;

void SceneOverlay::SetMarkers(const std::vector<Eigen::Vector3f>& points_mm) { DrawMarkers(points_mm, false); }

void SceneOverlay::SetMarkerPairs(const std::vector<Eigen::Vector3f>& points_mm) { DrawMarkers(points_mm, true); }

void SceneOverlay::DrawMarkers(const std::vector<Eigen::Vector3f>& points_mm, bool pairs_only) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices, lines;
  for (const Eigen::Vector3f& p : points_mm) {
    const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
    vertices->InsertNextCell(1, &id);
    if (id > 0 && (!pairs_only || id % 2 == 1)) {
      const vtkIdType segment[2] = {id - 1, id};
      lines->InsertNextCell(2, segment);
    }
  }
  impl_->markers->Initialize();
  impl_->markers->SetPoints(points);
  impl_->markers->SetVerts(vertices);
  impl_->markers->SetLines(lines);
  impl_->viewport->RedrawAll();
}

void SceneOverlay::SetBoxOutline(const std::optional<Eigen::AlignedBox3f>& box_mm) {
  impl_->box->Initialize();
  if (box_mm) {
    vtkNew<vtkPoints> points;
    for (int corner = 0; corner < 8; ++corner) {
      // Corner bits: x (1), y (2), z (4) at the box's maximum.
      const Eigen::Vector3f c = box_mm->corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner));
      points->InsertNextPoint(c.x(), c.y(), c.z());
    }
    vtkNew<vtkCellArray> edges;
    for (int a = 0; a < 8; ++a) {
      for (const int bit : {1, 2, 4}) {
        const int b = a | bit;
        if (b == a) continue;
        const vtkIdType edge[2] = {a, b};
        edges->InsertNextCell(2, edge);
      }
    }
    impl_->box->SetPoints(points);
    impl_->box->SetLines(edges);
  }
  impl_->viewport->RedrawAll();
}

}  // namespace colorscan::ui
