// colorscan-merge-eval: a merged project measured against its simulator ground truth (the
// figures of issue 5 and docs CLI.md, "Demo report"): pose errors at the object's centre,
// surface RMS / p95 and color RMSE of the model, coverage, and with MESH.ply the mesh's holes,
// seams and topology. Evaluation only; run after `colorscan-cli merge PROJECT`.
// Usage: colorscan-merge-eval PROJECT GROUND_TRUTH_DIR [MESH.ply]
#include <cstdio>
#include <exception>

#include <nlohmann/json.hpp>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/mesh_accuracy.h"
#include "core/fusion/mesh_topology.h"
#include "app/project/project.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"

int main(int argc, char** argv) {
  using namespace colorscan;
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: colorscan-merge-eval PROJECT GROUND_TRUTH_DIR [MESH.ply]\n");
    return 2;
  }
  try {
    const std::string project = argv[1];
    const app::GroundTruth truth = app::ReadGroundTruth(argv[2]);
    const nlohmann::json reg = nlohmann::json::parse(core::ReadWholeFile(project + "/registration.json"));
    std::vector<Eigen::Isometry3d> poses;
    std::vector<bool> registered;
    std::vector<core::PointCloud> frames;
    for (const auto& f : reg["frames"]) {
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = f["model_from_frame"][r][c].get<double>();
      poses.emplace_back(m);
      registered.push_back(f["registered"].get<bool>());
      frames.push_back(core::ReadPly(project + "/" + f["file"].get<std::string>()));
    }
    const app::PoseErrors e = app::MeasurePoseErrors(poses, registered, truth);
    const core::PointCloud model = core::ReadPly(project + "/model.ply");
    const core::SurfaceAccuracy a = core::MeasureSurfaceAccuracy(model, app::ObjectInModel(truth));
    int count = 0;
    for (const bool r : registered) count += r;
    std::printf("frames registered %d of %zu\n", count, registered.size());
    std::printf("pose_rot_err_deg_max %.4f\npose_trans_err_mm_max %.4f\n", e.max_rotation_deg, e.max_translation_mm);
    std::printf("model points %zu\nsurface_rms_mm %.4f\nsurface_p95_mm %.4f\ncolor_rmse %.2f\n", model.size(),
                a.surface_rms_mm, a.surface_p95_mm, a.color_rmse);
    std::printf("coverage %.4f\n", app::MeasureCoverage(model, frames, truth));
    if (argc == 4) {  // the mesh: holes (coverage at 0.5 mm) and seams (steps across frame borders)
      const core::TriangleMesh mesh = core::ReadPlyMesh(argv[3]);
      const app::MeshAccuracy m = app::MeasureMeshAccuracy(mesh, frames, truth);
      std::printf("mesh faces %zu\nmesh_coverage_0.5mm %.4f\n", mesh.faces.size(), m.coverage);
      core::PointCloud vertices;
      vertices.positions_mm = mesh.vertices_mm;
      const core::SurfaceAccuracy mesh_surface = core::MeasureSurfaceAccuracy(vertices, app::ObjectInModel(truth));
      std::printf("mesh vertices surface_rms_mm %.4f p95 %.4f\n", mesh_surface.surface_rms_mm, mesh_surface.surface_p95_mm);
      std::printf("mesh color step border %.3f interior %.3f (%zu / %zu edges)\n", m.border_color_step,
                  m.interior_color_step, m.border_edges, m.interior_edges);
      std::printf("mesh geometry step border %.4f interior %.4f mm\n", m.border_geometry_step_mm, m.interior_geometry_step_mm);
      const core::MeshTopology t = core::CheckTopology(mesh);
      std::printf("mesh boundary_edges %zu non_manifold_vertices %zu edges_over_two_faces %zu misoriented_edges %zu\n",
                  t.boundary_edges, t.non_manifold_vertices, t.edges_over_two_faces, t.misoriented_edges);
    }
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-merge-eval: %s\n", ex.what());
    return 1;
  }
}
