#include "ui/viewport/scene_overlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

void SetMarkerLook(vtkProperty* look, double grey, double point_size_px, double line_width_px) {
  look->SetColor(grey, grey, grey);
  look->SetPointSize(static_cast<float>(point_size_px));
  look->SetLineWidth(static_cast<float>(line_width_px));
  look->SetLighting(false);
}

}  // namespace

struct SceneOverlay::Impl {
  explicit Impl(VtkViewport* v);
  ~Impl();

  VtkViewport* viewport;
  // The markers' own renderer, layer 1 of the viewport's window on the scene's camera: drawn
  // after the scene at every render and erasing nothing (neither colors nor depth), so the
  // cloud's progressive passes drawn later (erase off) do not cover a marker on a picked point
  // point by point: the overlay comes last and wins the tie. Nearer geometry still hides it.
  vtkNew<vtkRenderer> overlay;
  vtkNew<vtkPolyData> markers;
  vtkNew<vtkPolyDataMapper> markers_mapper;
  vtkNew<vtkActor> markers_actor;
  vtkNew<vtkActor> markers_outline_actor;  // the same markers, larger and black, drawn first
  vtkNew<vtkPolyData> box;
  vtkNew<vtkPolyDataMapper> box_mapper;
  vtkNew<vtkActor> box_actor;
};

SceneOverlay::Impl::Impl(VtkViewport* v) : viewport(v) {
  markers_mapper->SetInputData(markers);
  markers_mapper->ScalarVisibilityOff();
  // White inside a black ring: one of the two stands out on any color of point (a single hue
  // vanishes on a frame shaded in it, as yellow did on the yellow frame).
  const double ratio = viewport->devicePixelRatioF();
  markers_outline_actor->SetMapper(markers_mapper);
  SetMarkerLook(markers_outline_actor->GetProperty(), 0.0, 15 * ratio, 4 * ratio);
  markers_outline_actor->PickableOff();
  markers_actor->SetMapper(markers_mapper);
  SetMarkerLook(markers_actor->GetProperty(), 1.0, 11 * ratio, 2 * ratio);
  markers_actor->PickableOff();
  box_mapper->SetInputData(box);
  box_actor->SetMapper(box_mapper);
  box_actor->GetProperty()->SetColor(0.3, 0.8, 1.0);
  box_actor->GetProperty()->SetLighting(false);
  box_actor->PickableOff();
  vtkRenderWindow* window = viewport->renderer()->GetRenderWindow();
  window->SetNumberOfLayers(2);
  overlay->SetLayer(1);
  overlay->SetErase(0);
  overlay->InteractiveOff();  // the interactor moves the scene's camera, which the overlay shares
  overlay->SetActiveCamera(viewport->renderer()->GetActiveCamera());
  window->AddRenderer(overlay);
  // The ring first, the white over it (same depth: the later one wins).
  overlay->AddActor(markers_outline_actor);
  overlay->AddActor(markers_actor);
  viewport->renderer()->AddActor(box_actor);
}

SceneOverlay::Impl::~Impl() {
  if (vtkRenderWindow* window = viewport->renderer()->GetRenderWindow()) window->RemoveRenderer(overlay);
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
