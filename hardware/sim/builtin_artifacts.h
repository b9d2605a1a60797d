#pragma once
// The check artifacts of VDI/VDE 2634 part 2 as built-in objects of the simulated rig
// (`--rig sim:sphere-bar`, `--rig sim:flat-plate`): a sphere bar and a flat plate with a matte
// surface. Their exact geometry is ground truth (ground_truth/artifact.json); the check itself
// reads only their nominal definition (resources/artifacts/*.json, core/evaluation/artifact.h).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::hw::sim {

// The true geometry of a built-in artifact, in object coordinates (mm, z up, resting on z = 0).
struct ArtifactTruth {
  std::string name;
  // Sphere bar: the sphere centres and their diameter.
  std::vector<Eigen::Vector3d> sphere_centers_mm;
  double sphere_diameter_mm = 0;
  // Flat plate: a point of its top face and the face's unit normal (perfectly flat).
  Eigen::Vector3d plane_point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
};

// "sphere-bar" or "flat-plate".
bool IsBuiltinArtifact(const std::string& name);
core::TriangleMesh MakeBuiltinArtifact(const std::string& name);
// Throws core::InputError for a name that is not an artifact.
ArtifactTruth BuiltinArtifactTruth(const std::string& name);
// Writes the truth as JSON (the centres, diameter or plane, object coordinates).
void WriteArtifactTruth(const std::string& path, const ArtifactTruth& truth);

}  // namespace colorscan::hw::sim
