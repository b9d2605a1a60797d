#pragma once
// Which frame points the simulator's truth says are the object's, and what a support removal
// kept of each (test_support_removal_sim, test_turntable).
#include <vector>

#include "app/evaluation/ground_truth.h"
#include "core/evaluation/mesh_distance.h"
#include "core/geometry/point_cloud.h"

namespace colorscan::testing_support {

// Per frame and point: closer to the object at its true pose than to the support.
inline std::vector<std::vector<bool>> ObjectLabels(const std::vector<core::PointCloud>& frames, const app::GroundTruth& truth) {
  const core::MeshDistance support(*truth.support);
  std::vector<std::vector<bool>> labels;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    core::TriangleMesh posed = truth.object;
    for (auto& v : posed.vertices_mm) v = (truth.world_from_object.at(f) * v.cast<double>()).cast<float>();
    const core::MeshDistance object(posed);
    std::vector<bool> is_object;
    for (const auto& p : frames[f].positions_mm) is_object.push_back(object.Closest(p).distance_mm < support.Closest(p).distance_mm);
    labels.push_back(std::move(is_object));
  }
  return labels;
}

struct SupportTally {
  std::size_t object = 0, object_kept = 0;
  std::size_t support = 0, support_kept = 0;
};

// Counts what `kept` (the frames after a support removal, which keeps the points' order) holds
// of the object's and of the support's points: a kept point is found by walking its frame along.
inline SupportTally TallyKept(const std::vector<core::PointCloud>& frames, const std::vector<std::vector<bool>>& labels,
                              const std::vector<core::PointCloud>& kept) {
  SupportTally t;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::size_t next = 0;
    for (std::size_t i = 0; i < frames[f].size(); ++i) {
      const bool was_kept = next < kept[f].size() && kept[f].positions_mm[next] == frames[f].positions_mm[i];
      next += was_kept;
      const bool object = labels[f][i];
      t.object += object, t.object_kept += object && was_kept;
      t.support += !object, t.support_kept += !object && was_kept;
    }
  }
  return t;
}

}  // namespace colorscan::testing_support
