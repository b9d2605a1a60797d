#pragma once
// Grouping blob centres into lattices: starting from one blob and its two nearest
// non-parallel neighbours, each lattice grows by predicting where the next grid node lies
// (extrapolating the last step, which follows the perspective) and taking the blob found
// there, within a tolerance. Two planes' grids seen at an angle do not continue into each
// other, so each plane of the target becomes its own lattice. Internal to pit_detection.

#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

struct LatticeNode {
  int blob = 0;        // index into the centres given
  int i = 0, j = 0;    // lattice coordinates, relative to the seed
};

struct Lattice {
  std::vector<LatticeNode> nodes;
  Eigen::Vector2d axis_i = Eigen::Vector2d::Zero(), axis_j = Eigen::Vector2d::Zero();  // mean steps, px
};

// Every lattice of at least `min_nodes` nodes among the centres, largest first.
std::vector<Lattice> FindLattices(const std::vector<Eigen::Vector2d>& centres, double tolerance, int min_nodes);

}  // namespace colorscan::core
