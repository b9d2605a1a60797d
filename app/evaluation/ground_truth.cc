#include "app/evaluation/ground_truth.h"

#include <filesystem>

#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"
#include "core/io/ply.h"

namespace colorscan::app {

core::TriangleMesh GroundTruth::WorldSurface(int frame_index) const {
  if (frame_index < 0 || frame_index >= int(world_from_object.size()))
    throw core::InputError("ground truth has no pose for frame " + std::to_string(frame_index));
  core::TriangleMesh posed = object;
  const Eigen::Isometry3f pose = world_from_object[frame_index].cast<float>();
  for (auto& v : posed.vertices_mm) v = pose * v;
  return support ? core::MergeMeshes(posed, *support) : posed;
}

GroundTruth ReadGroundTruth(const std::string& dir) {
  GroundTruth truth;
  truth.calibration = core::ReadCalibration(dir + "/calibration.json");
  truth.object = core::ReadPlyMesh(dir + "/object.ply");
  if (std::filesystem::exists(dir + "/support.ply")) truth.support = core::ReadPlyMesh(dir + "/support.ply");
  const std::string poses_path = dir + "/poses.json";
  const core::JsonFields f(poses_path);
  const core::Json root = f.Parse(core::ReadWholeFile(poses_path));
  const core::Json& frames = f.Get(root, "frames", "");
  if (!frames.is_array()) f.Fail("frames", "an array");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = "frames[" + std::to_string(i) + "]";
    Eigen::Isometry3d a, b;
    a.matrix() = f.Matrix<4, 4>(f.Get(frames[i], "world_from_object", at), at + ".world_from_object");
    b.matrix() = f.Matrix<4, 4>(f.Get(frames[i], "model_from_frame", at), at + ".model_from_frame");
    truth.world_from_object.push_back(a);
    truth.model_from_frame.push_back(b);
  }
  return truth;
}

core::SurfaceAccuracy MeasureFrame(const core::PointCloud& frame_points, const GroundTruth& truth, int frame_index) {
  return core::MeasureSurfaceAccuracy(frame_points, truth.WorldSurface(frame_index));
}

}  // namespace colorscan::app
