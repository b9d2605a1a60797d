#include "core/calibration/pit_lattice.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace colorscan::core {
namespace {

using Key = std::pair<int, int>;

int Nearest(const std::vector<Eigen::Vector2d>& centres, const std::vector<bool>& taken, const Eigen::Vector2d& at,
            double within) {
  int best = -1;
  double best_distance = within;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    if (taken[k]) continue;
    const double distance = (centres[k] - at).norm();
    if (distance < best_distance) best_distance = distance, best = int(k);
  }
  return best;
}

// The seed's two lattice steps: its nearest neighbour, and the nearest one that is not
// (anti)parallel to it and of a similar length.
bool SeedSteps(const std::vector<Eigen::Vector2d>& centres, const std::vector<bool>& taken, int seed,
               Eigen::Vector2d* step_i, Eigen::Vector2d* step_j) {
  std::vector<std::pair<double, int>> by_distance;
  for (std::size_t k = 0; k < centres.size(); ++k)
    if (!taken[k] && int(k) != seed) by_distance.push_back({(centres[k] - centres[seed]).norm(), int(k)});
  std::sort(by_distance.begin(), by_distance.end());
  if (by_distance.size() < 2) return false;
  *step_i = centres[by_distance[0].second] - centres[seed];
  for (std::size_t n = 1; n < std::min<std::size_t>(by_distance.size(), 8); ++n) {
    const Eigen::Vector2d d = centres[by_distance[n].second] - centres[seed];
    const double cos_angle = std::abs(d.dot(*step_i)) / (d.norm() * step_i->norm());
    const double ratio = d.norm() / step_i->norm();
    if (cos_angle < 0.8 && ratio < 2.0) {
      *step_j = d;
      return true;
    }
  }
  return false;
}

Lattice Grow(const std::vector<Eigen::Vector2d>& centres, std::vector<bool>& taken, int seed,
             const Eigen::Vector2d& step_i, const Eigen::Vector2d& step_j, double tolerance) {
  std::map<Key, int> blob_at;
  std::map<Key, std::pair<Eigen::Vector2d, Eigen::Vector2d>> steps_at;  // local (i, j) steps
  std::deque<Key> queue{{0, 0}};
  blob_at[{0, 0}] = seed;
  steps_at[{0, 0}] = {step_i, step_j};
  taken[seed] = true;
  const int moves[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!queue.empty()) {
    const Key node = queue.front();
    queue.pop_front();
    const Eigen::Vector2d here = centres[blob_at[node]];
    const auto [local_i, local_j] = steps_at[node];
    for (const auto& m : moves) {
      const Key next{node.first + m[0], node.second + m[1]};
      if (blob_at.count(next)) continue;
      // Extrapolate the step that led here when there is one (it carries the perspective).
      const Key back{node.first - m[0], node.second - m[1]};
      Eigen::Vector2d step = m[0] * local_i + m[1] * local_j;
      if (blob_at.count(back)) step = here - centres[blob_at[back]];
      const int found = Nearest(centres, taken, here + step, tolerance * step.norm());
      if (found < 0) continue;
      taken[found] = true;
      blob_at[next] = found;
      const Eigen::Vector2d actual = centres[found] - here;
      steps_at[next] = m[0] != 0 ? std::make_pair(Eigen::Vector2d(actual * m[0]), local_j)
                                 : std::make_pair(local_i, Eigen::Vector2d(actual * m[1]));
      queue.push_back(next);
    }
  }
  Lattice lattice;
  int count_i = 0, count_j = 0;
  for (const auto& [key, blob] : blob_at) {
    lattice.nodes.push_back({blob, key.first, key.second});
    const auto right = blob_at.find({key.first + 1, key.second});
    if (right != blob_at.end()) lattice.axis_i += centres[right->second] - centres[blob], ++count_i;
    const auto up = blob_at.find({key.first, key.second + 1});
    if (up != blob_at.end()) lattice.axis_j += centres[up->second] - centres[blob], ++count_j;
  }
  if (count_i) lattice.axis_i /= count_i;
  if (count_j) lattice.axis_j /= count_j;
  return lattice;
}

}  // namespace

std::vector<Lattice> FindLattices(const std::vector<Eigen::Vector2d>& centres, double tolerance, int min_nodes) {
  std::vector<Lattice> lattices;
  std::vector<bool> taken(centres.size(), false);
  for (std::size_t seed = 0; seed < centres.size(); ++seed) {
    if (taken[seed]) continue;
    Eigen::Vector2d step_i, step_j;
    if (!SeedSteps(centres, taken, int(seed), &step_i, &step_j)) continue;
    std::vector<bool> trial = taken;
    Lattice lattice = Grow(centres, trial, int(seed), step_i, step_j, tolerance);
    if (int(lattice.nodes.size()) < min_nodes) continue;  // a stray blob; its neighbours may seed better
    taken = trial;
    lattices.push_back(std::move(lattice));
  }
  std::sort(lattices.begin(), lattices.end(),
            [](const Lattice& a, const Lattice& b) { return a.nodes.size() > b.nodes.size(); });
  return lattices;
}

}  // namespace colorscan::core
