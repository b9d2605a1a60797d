#include "core/registration/pose_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include <Eigen/Cholesky>

namespace colorscan::core {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Vector6d Log(const Eigen::Isometry3d& t) {
  const Eigen::AngleAxisd aa(t.linear());
  Vector6d v;
  v << aa.axis() * aa.angle(), t.translation();
  return v;
}

Eigen::Isometry3d Exp(const Vector6d& x) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double angle = x.head<3>().norm();
  if (angle > 0) t.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
  t.translation() = x.tail<3>();
  return t;
}

// The residual of edge e expressed in frame i: the motion that would take the measured pose to
// the one the current estimate implies.
Vector6d Residual(const std::vector<Eigen::Isometry3d>& x, const PoseGraphEdge& e) {
  return Log(x[e.i].inverse() * x[e.j] * e.i_from_j.inverse());
}

// One Gauss-Newton step over every non-anchor pose, Jacobians by central differences of the
// left perturbation X_k <- exp(d) X_k (6 x 6 per edge end: cheap for tens of frames).
bool Step(std::vector<Eigen::Isometry3d>* x, const std::vector<PoseGraphEdge>& edges, int anchor,
          const std::vector<int>& slot, int unknowns) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(unknowns, unknowns);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(unknowns);
  const double eps = 1e-6;
  for (const PoseGraphEdge& e : edges) {
    if (!e.kept) continue;
    const Vector6d r = Residual(*x, e);
    Eigen::Matrix<double, 6, 12> j = Eigen::Matrix<double, 6, 12>::Zero();
    const int ends[2] = {e.i, e.j};
    for (int end = 0; end < 2; ++end) {
      if (ends[end] == anchor || slot[ends[end]] < 0) continue;
      for (int k = 0; k < 6; ++k) {
        Vector6d d = Vector6d::Zero();
        d(k) = eps;
        std::vector<Eigen::Isometry3d> plus = *x, minus = *x;
        plus[ends[end]] = Exp(d) * (*x)[ends[end]];
        minus[ends[end]] = Exp(-d) * (*x)[ends[end]];
        j.col(end * 6 + k) = (Residual(plus, e) - Residual(minus, e)) / (2 * eps);
      }
    }
    for (int a = 0; a < 2; ++a) {
      if (ends[a] == anchor || slot[ends[a]] < 0) continue;
      const auto ja = j.middleCols<6>(a * 6);
      g.segment<6>(slot[ends[a]]) += ja.transpose() * e.information * r;
      for (int b = 0; b < 2; ++b) {
        if (ends[b] == anchor || slot[ends[b]] < 0) continue;
        h.block<6, 6>(slot[ends[a]], slot[ends[b]]) += ja.transpose() * e.information * j.middleCols<6>(b * 6);
      }
    }
  }
  h.diagonal().array() += 1e-6 * (h.diagonal().array().abs() + 1.0);
  const Eigen::VectorXd dx = -h.ldlt().solve(g);
  if (!dx.allFinite()) return false;
  for (std::size_t k = 0; k < x->size(); ++k)
    if (slot[k] >= 0) (*x)[k] = Exp(dx.segment<6>(slot[k])) * (*x)[k];
  return dx.norm() > 1e-10;
}

}  // namespace

double RotationAngleDeg(const Eigen::Isometry3d& t) { return Eigen::AngleAxisd(t.linear()).angle() * 180 / M_PI; }
double TranslationAtMm(const Eigen::Isometry3d& t, const Eigen::Vector3d& p) { return (t * p - p).norm(); }

namespace {

// The maximum spanning tree of the kept edges from the anchor (Prim's algorithm on the
// heaviest edges: the most reliable pairs carry the first guess), with its poses.
struct SpanningTree {
  std::vector<Eigen::Isometry3d> pose;
  std::vector<bool> connected;
  std::vector<int> parent_edge;  // the tree edge towards the anchor, -1 at the anchor and unconnected frames
  std::vector<int> depth;        // tree edges to the anchor
};

SpanningTree GrowTree(int frames, const std::vector<PoseGraphEdge>& edges, const std::vector<double>& weights, int anchor) {
  SpanningTree tree{std::vector<Eigen::Isometry3d>(frames, Eigen::Isometry3d::Identity()), std::vector<bool>(frames, false),
                    std::vector<int>(frames, -1), std::vector<int>(frames, 0)};
  if (anchor < 0 || anchor >= frames) return tree;
  tree.connected[anchor] = true;
  using Item = std::pair<double, int>;  // weight, edge
  std::priority_queue<Item> queue;
  auto push_edges_of = [&](int frame) {
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (edges[e].kept && (edges[e].i == frame || edges[e].j == frame)) queue.push({weights[e], int(e)});
  };
  push_edges_of(anchor);
  while (!queue.empty()) {
    const int index = queue.top().second;
    const PoseGraphEdge& e = edges[index];
    queue.pop();
    if (tree.connected[e.i] == tree.connected[e.j]) continue;
    const bool from_i = tree.connected[e.i];
    const int from = from_i ? e.i : e.j, to = from_i ? e.j : e.i;
    tree.pose[to] = from_i ? tree.pose[e.i] * e.i_from_j : tree.pose[e.j] * e.i_from_j.inverse();
    tree.connected[to] = true;
    tree.parent_edge[to] = index;
    tree.depth[to] = tree.depth[from] + 1;
    push_edges_of(to);
  }
  return tree;
}

// The tree edges on the path between frames a and b (both connected).
std::vector<int> TreePath(const SpanningTree& tree, const std::vector<PoseGraphEdge>& edges, int a, int b) {
  std::vector<int> path;
  auto climb = [&](int* frame) {
    const PoseGraphEdge& e = edges[tree.parent_edge[*frame]];
    path.push_back(tree.parent_edge[*frame]);
    *frame = e.i == *frame ? e.j : e.i;
  };
  while (a != b) climb(tree.depth[a] >= tree.depth[b] ? &a : &b);
  return path;
}

}  // namespace

std::vector<Eigen::Isometry3d> SpanningTreePoses(int frames, const std::vector<PoseGraphEdge>& edges,
                                                 const std::vector<double>& weights, int anchor,
                                                 std::vector<bool>* connected) {
  SpanningTree tree = GrowTree(frames, edges, weights, anchor);
  *connected = tree.connected;
  return tree.pose;
}

int ResolveGrossConflicts(int frames, std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& o) {
  int ambiguous = 0;
  for (auto& e : *edges) e.ambiguous = false;
  for (;;) {
    std::vector<double> weights;
    for (const auto& e : *edges) weights.push_back(e.weight);
    const SpanningTree tree = GrowTree(frames, *edges, weights, o.anchor);
    int worst = -1;
    double worst_deg = 0;
    for (std::size_t k = 0; k < edges->size(); ++k) {
      const PoseGraphEdge& e = (*edges)[k];
      if (!e.kept || !tree.connected[e.i] || !tree.connected[e.j] || tree.parent_edge[e.i] == int(k) ||
          tree.parent_edge[e.j] == int(k))
        continue;
      const Eigen::Isometry3d miss = tree.pose[e.i].inverse() * tree.pose[e.j] * e.i_from_j.inverse();
      const double deg = RotationAngleDeg(miss);
      const bool gross = deg > o.gross_conflict_deg || TranslationAtMm(miss, o.centre_mm) > o.gross_conflict_mm;
      if (gross && (worst < 0 || deg > worst_deg)) worst = int(k), worst_deg = deg;
    }
    if (worst < 0) return ambiguous;
    PoseGraphEdge& rival = (*edges)[worst];
    rival.kept = false;
    int tied = 0;
    for (const int p : TreePath(tree, *edges, rival.i, rival.j))
      if ((*edges)[p].weight - rival.weight < o.conflict_weight_margin)
        (*edges)[p].kept = false, (*edges)[p].ambiguous = true, ++tied;
    if (tied > 0) ambiguous += tied + 1, rival.ambiguous = true;
  }
}

int PruneByTriangles(std::vector<PoseGraphEdge>* edges, const PoseGraphOptions& o) {
  std::map<std::pair<int, int>, int> index;
  for (std::size_t e = 0; e < edges->size(); ++e) index[{(*edges)[e].i, (*edges)[e].j}] = int(e);
  auto relative = [&](int a, int b, Eigen::Isometry3d* a_from_b) {  // from a kept edge in either direction
    if (const auto it = index.find({a, b}); it != index.end() && (*edges)[it->second].kept)
      return *a_from_b = (*edges)[it->second].i_from_j, true;
    if (const auto it = index.find({b, a}); it != index.end() && (*edges)[it->second].kept)
      return *a_from_b = (*edges)[it->second].i_from_j.inverse(), true;
    return false;
  };
  int frames = 0;
  for (const auto& e : *edges) frames = std::max({frames, e.i + 1, e.j + 1});
  std::vector<int> consistent, inconsistent;
  auto count = [&] {
    consistent.assign(edges->size(), 0), inconsistent.assign(edges->size(), 0);
    for (std::size_t e = 0; e < edges->size(); ++e) {
      if (!(*edges)[e].kept) continue;
      const int i = (*edges)[e].i, j = (*edges)[e].j;
      for (int k = 0; k < frames; ++k) {
        Eigen::Isometry3d j_from_k, k_from_i;
        if (k == i || k == j || !relative(j, k, &j_from_k) || !relative(k, i, &k_from_i)) continue;
        const Eigen::Isometry3d loop = (*edges)[e].i_from_j * j_from_k * k_from_i;
        const bool ok = RotationAngleDeg(loop) < o.max_edge_rotation_deg && TranslationAtMm(loop, o.centre_mm) < o.max_edge_translation_mm;
        ++(ok ? consistent : inconsistent)[e];
      }
    }
  };
  // One edge at a time, the most contradicted first: a wrong edge makes the triangles of its
  // right neighbours look bad too, until it is gone.
  int dropped = 0;
  for (;;) {
    count();
    int worst = -1, worst_score = 0;
    for (std::size_t e = 0; e < edges->size(); ++e) {
      const int score = inconsistent[e] - consistent[e];
      if ((*edges)[e].kept && score > worst_score) worst_score = score, worst = int(e);
    }
    if (worst < 0) break;
    (*edges)[worst].kept = false;
    ++dropped;
  }
  for (std::size_t e = 0; e < edges->size(); ++e) (*edges)[e].weight = 1.0 + consistent[e];
  return dropped;
}

PoseGraphResult OptimizePoseGraph(const std::vector<Eigen::Isometry3d>& initial, std::vector<PoseGraphEdge>* edges,
                                  const PoseGraphOptions& o) {
  PoseGraphResult result;
  result.model_from_frame = initial;
  const int frames = int(initial.size());
  auto kept_edges = [&] { return std::count_if(edges->begin(), edges->end(), [](const PoseGraphEdge& e) { return e.kept; }); };
  const auto kept_before = kept_edges();
  result.edges_ambiguous = ResolveGrossConflicts(frames, edges, o);
  const bool conflicts_dropped = kept_edges() != kept_before;
  for (int round = 0; round < frames * 4 + 1; ++round) {
    std::vector<double> weights;
    for (const auto& e : *edges) weights.push_back(e.weight);
    std::vector<bool> connected;
    // The caller's initial poses hold only while every edge they were grown from is kept.
    const bool use_initial = round == 0 && !conflicts_dropped;
    result.model_from_frame = SpanningTreePoses(frames, *edges, weights, o.anchor, &connected);
    if (use_initial) result.model_from_frame = initial;
    std::vector<int> slot(frames, -1);
    int unknowns = 0;
    for (int k = 0; k < frames; ++k)
      if (k != o.anchor && connected[k]) slot[k] = unknowns, unknowns += 6;
    for (int it = 0; it < o.max_iterations && unknowns > 0; ++it) {
      const bool moved = Step(&result.model_from_frame, *edges, o.anchor, slot, unknowns);
      if (o.on_iteration) o.on_iteration(result.model_from_frame, connected);
      if (!moved) break;
    }
    result.connected = connected;
    // Drop the one worst disagreeing edge, then solve again (one at a time: a single wrong
    // edge can make its right neighbours look wrong until it is gone).
    int worst = -1;
    double worst_score = 1.0;
    result.max_rotation_residual_deg = result.max_translation_residual_mm = 0;
    for (std::size_t e = 0; e < edges->size(); ++e) {
      const PoseGraphEdge& edge = (*edges)[e];
      if (!edge.kept || !connected[edge.i] || !connected[edge.j]) continue;
      const Eigen::Isometry3d r = result.model_from_frame[edge.i].inverse() * result.model_from_frame[edge.j] * edge.i_from_j.inverse();
      const double rot = RotationAngleDeg(r), trans = TranslationAtMm(r, o.centre_mm);
      result.max_rotation_residual_deg = std::max(result.max_rotation_residual_deg, rot);
      result.max_translation_residual_mm = std::max(result.max_translation_residual_mm, trans);
      const double score = std::max(rot / o.max_edge_rotation_deg, trans / o.max_edge_translation_mm);
      if (score > worst_score) worst_score = score, worst = int(e);
    }
    if (worst < 0) break;
    (*edges)[worst].kept = false;
  }
  for (const auto& e : *edges) (e.kept ? result.edges_kept : result.edges_dropped)++;
  for (int k = 0; k < frames; ++k)
    if (!result.connected[k]) result.model_from_frame[k] = Eigen::Isometry3d::Identity();
  return result;
}

}  // namespace colorscan::core
