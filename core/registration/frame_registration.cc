#include "core/registration/frame_registration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

#include "core/common/errors.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/self_depth_noise.h"

namespace colorscan::core {
namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// What one frame brings to registration, prepared once.
struct PreparedFrame {
  std::vector<std::unique_ptr<IcpTarget>> targets;  // ICP levels (as source and as target), coarse to fine
  std::vector<const IcpTarget*> target_ptrs;
  std::unique_ptr<IcpTarget> own_coarse;            // features and RANSAC, when no ICP level has their voxel
  const IcpTarget* coarse = nullptr;                // the cloud (with normals) and tree features use
  Features features;
  double self_color_disagreement = 0;               // SelfColorDisagreement of the finest level
  double self_depth_noise_mm = 0;                   // SelfDepthNoiseMm of the finest level
};

PointCloud WithNormals(const PointCloud& object, float voxel_mm, const FrameRegistrationOptions& o) {
  PointCloud cloud = VoxelDownsample(object, voxel_mm);
  NormalOptions normals;
  normals.neighbours = o.normal_neighbours;
  normals.viewpoint_mm = o.viewpoint_mm;
  EstimateNormals(&cloud, normals);
  return cloud;
}

void Prepare(const PointCloud& object, const FrameRegistrationOptions& o, PreparedFrame* p) {
  for (const IcpLevel& level : o.icp.levels) {
    p->targets.push_back(std::make_unique<IcpTarget>(WithNormals(object, level.voxel_mm, o)));
    p->target_ptrs.push_back(p->targets.back().get());
    if (level.voxel_mm == o.feature_voxel_mm && !p->coarse) p->coarse = p->targets.back().get();
  }
  if (!p->coarse) {
    p->own_coarse = std::make_unique<IcpTarget>(WithNormals(object, o.feature_voxel_mm, o));
    p->coarse = p->own_coarse.get();
  }
  p->features = ComputeFeatures(p->coarse->cloud, o.features);
  p->self_color_disagreement = SelfColorDisagreement(*p->targets.back());
  p->self_depth_noise_mm = SelfDepthNoiseMm(*p->targets.back());
}

// NeighbourhoodColorAgreement at the finest level, within that level's reach.
double ColorAgreement(const PreparedFrame& source, const PreparedFrame& target, const Eigen::Isometry3d& target_from_source,
                      const FrameRegistrationOptions& o) {
  return NeighbourhoodColorAgreement(*source.targets.back(), *target.targets.back(), target_from_source,
                                     o.icp.levels.back().max_distance_mm, o.color_agreement_neighbours);
}

// The color agreement a pair of these frames needs (FrameRegistrationOptions).
double ColorAgreementLimit(const PreparedFrame& source, const PreparedFrame& target, const FrameRegistrationOptions& o) {
  const double own = std::max(source.self_color_disagreement, target.self_color_disagreement);
  return 1.0 - std::max(1.0 - o.min_edge_color_agreement, o.color_disagreement_factor * own);
}

// The ICP RMS a pair of these frames may have (FrameRegistrationOptions): two frames with depth
// noise s and t fit each other no better than about hypot(s, t).
double EdgeRmsLimit(const PreparedFrame& source, const PreparedFrame& target, const FrameRegistrationOptions& o) {
  return std::max(o.max_edge_rms_mm,
                  o.edge_rms_noise_factor * std::hypot(source.self_depth_noise_mm, target.self_depth_noise_mm));
}

bool Acceptable(const IcpResult& r, const PairReport& p, const FrameRegistrationOptions& o, double min_overlap) {
  return r.fitness >= min_overlap && r.rms_mm <= p.rms_limit_mm && r.color_rms <= o.max_edge_color_rms &&
         p.color_agreement >= p.color_agreement_limit;
}

PoseGraphEdge EdgeOf(const PairReport& pair, const IcpResult& icp) {
  PoseGraphEdge e;
  e.i = pair.i, e.j = pair.j;
  e.i_from_j = icp.target_from_source;
  e.information = icp.information;
  return e;
}

// ICP of the pairs not yet edges, started from where the graph puts them: loop closures the
// descriptors missed.
void AddPredictedEdges(const std::vector<PreparedFrame>& prepared, const FrameRegistrationOptions& o,
                       const PoseGraphResult& graph, std::vector<PairReport>* pairs, std::vector<PoseGraphEdge>* edges,
                       std::vector<IcpResult>* icp_of_edge, double min_overlap, Progress& progress) {
  std::vector<int> todo;
  for (std::size_t k = 0; k < pairs->size(); ++k) {
    const PairReport& p = (*pairs)[k];
    if (!p.accepted && graph.connected[p.i] && graph.connected[p.j]) todo.push_back(int(k));
  }
  std::mutex lock;
  std::size_t done = 0;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t t = 0; t < std::int64_t(todo.size()); ++t) {
    if (progress.IsCancelRequested()) continue;
    PairReport& p = (*pairs)[todo[t]];
    const Eigen::Isometry3d predicted = graph.model_from_frame[p.i].inverse() * graph.model_from_frame[p.j];
    // Only pairs the graph already brings close: quick overlap test at the coarse level first.
    if (Overlap(prepared[p.j].coarse->cloud, prepared[p.i].coarse->tree, predicted, 2 * o.feature_voxel_mm, 4) < min_overlap)
      continue;
    IcpOptions icp_options = o.icp;
    icp_options.abandon_below_fitness = min_overlap;  // as for the pairs: no edge, no fine levels
    const IcpResult icp = RefineIcpPrepared(prepared[p.j].target_ptrs, prepared[p.i].target_ptrs, predicted, icp_options);
    const double agreement = ColorAgreement(prepared[p.j], prepared[p.i], icp.target_from_source, o);
    std::lock_guard guard(lock);
    p.fitness = icp.fitness, p.rms_mm = icp.rms_mm, p.color_rms = icp.color_rms, p.color_agreement = agreement;
    p.target_from_source = icp.target_from_source;
    p.color_agreement_limit = ColorAgreementLimit(prepared[p.j], prepared[p.i], o);
    p.rms_limit_mm = EdgeRmsLimit(prepared[p.j], prepared[p.i], o);
    if (Acceptable(icp, p, o, min_overlap)) {
      p.accepted = true;
      edges->push_back(EdgeOf(p, icp));
      icp_of_edge->push_back(icp);
    }
    ++done;
    progress.Report("loop closures (pair " + std::to_string(done) + " of " + std::to_string(todo.size()) + ")", done,
                    todo.size());
  }
}

// One of the rival edges ResolveGrossConflicts left out, tried alone: the graph with it (and
// without the other rivals), and how many pairs then joined as loop closures.
struct RivalTrial {
  std::vector<PoseGraphEdge> edges;
  std::vector<IcpResult> icp_of_edge;
  std::vector<PairReport> pairs;
  int closures = 0;
};

// The trial with at least `margin` more loop closures than every other, if any: a right link
// brings the frames' other overlaps into place, where they fit and agree in color; a half turn
// puts paint on other paint (pebble seed 1: 18 against 5, docs/merging.md).
RivalTrial* ClearWinner(std::vector<RivalTrial>* trials, int margin) {
  RivalTrial* best = nullptr;
  for (RivalTrial& t : *trials)
    if (!best || t.closures > best->closures) best = &t;
  for (const RivalTrial& t : *trials)
    if (&t != best && t.closures + margin > best->closures) return nullptr;
  return best && best->closures >= margin ? best : nullptr;
}

}  // namespace

std::string FrameRegistrationOptions::Validate() const {
  if (const std::string bad = support.Validate(); !bad.empty()) return "support." + bad;
  if (!(feature_voxel_mm > 0.05f && feature_voxel_mm < 50)) return "feature_voxel_mm must be in (0.05, 50) mm";
  if (icp.levels.empty()) return "icp.levels must not be empty";
  for (const IcpLevel& l : icp.levels)
    if (!(l.voxel_mm > 0.01f) || !(l.max_distance_mm > 0) || l.max_iterations < 1 || !(l.stop_rotation_rad >= 0) ||
        !(l.stop_translation_mm >= 0))
      return "icp.levels need voxel_mm > 0.01, max_distance_mm > 0, max_iterations >= 1 and stop thresholds >= 0";
  if (!(icp.color_weight >= 0 && icp.color_weight < 1)) return "icp.color_weight must be in [0, 1)";
  if (!(min_overlap > 0 && min_overlap <= 1)) return "min_overlap must be in (0, 1]";
  if (!(weak_link_min_overlap >= 0 && weak_link_min_overlap <= 1)) return "weak_link_min_overlap must be in [0, 1]";
  if (!(max_edge_rms_mm > 0)) return "max_edge_rms_mm must be positive";
  if (!(edge_rms_noise_factor >= 0 && edge_rms_noise_factor < 100)) return "edge_rms_noise_factor must be in [0, 100)";
  if (!(min_edge_color_agreement >= 0 && min_edge_color_agreement <= 1)) return "min_edge_color_agreement must be in [0, 1]";
  if (!(color_disagreement_factor >= 0)) return "color_disagreement_factor must not be negative";
  if (color_agreement_neighbours < 1 || color_agreement_neighbours > 64) return "color_agreement_neighbours must be in [1, 64]";
  if (normal_neighbours < 5) return "normal_neighbours must be at least 5";
  if (min_rival_closure_margin < 1) return "min_rival_closure_margin must be at least 1";
  return {};
}

std::vector<PointCloud> ObjectPoints(const std::vector<PointCloud>& frames, const FrameRegistrationOptions& o) {
  std::vector<PointCloud> objects = frames;
  if (o.remove_support) RemoveSupport(&objects, o.support, o.turntable ? o.turntable->model_from_frame : std::vector<Eigen::Isometry3d>{});
  return objects;
}

FrameRegistrationResult RegisterFrames(const std::vector<PointCloud>& frames, const std::vector<std::string>& names,
                                       const FrameRegistrationOptions& o, Progress& progress) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("registration options: " + bad);
  if (frames.empty()) throw InputError("registration: no frames to register");
  if (o.turntable && o.turntable->model_from_frame.size() != frames.size())
    throw InputError("registration: the turntable seed has " + std::to_string(o.turntable->model_from_frame.size()) +
                     " poses for " + std::to_string(frames.size()) + " frames");
  const int n = int(frames.size());
  FrameRegistrationResult result;
  std::vector<PointCloud> objects = frames;
  progress.Report("support removal", 0, 1);
  auto stage_start = Clock::now();
  if (o.remove_support)  // on a turntable the object turns with the platter (support_removal.h)
    result.support = RemoveSupport(&objects, o.support, o.turntable ? o.turntable->model_from_frame : std::vector<Eigen::Isometry3d>{});
  result.seconds_support = SecondsSince(stage_start);
  stage_start = Clock::now();
  for (const auto& obj : objects) result.object_points.push_back(obj.size());
  std::mutex lock;

  // Frames are prepared in parallel, one per thread (the loops inside then run on that thread).
  std::vector<PreparedFrame> prepared(n);
  std::size_t frames_done = 0;
#pragma omp parallel for schedule(dynamic, 1)
  for (int f = 0; f < n; ++f) {
    if (progress.IsCancelRequested()) continue;
    Prepare(objects[f], o, &prepared[f]);
    std::lock_guard guard(lock);
    ++frames_done;
    progress.Report("features (frame " + std::to_string(frames_done) + " of " + std::to_string(n) + ")", frames_done,
                    std::size_t(n));
  }
  if (progress.IsCancelRequested()) return result.cancelled = true, result;

  result.seconds_features = SecondsSince(stage_start);
  stage_start = Clock::now();
  // Every pair: initial alignment from any rotation, then ICP; good pairs become edges.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) result.pairs.push_back({i, j});
  std::vector<PoseGraphEdge> edges;
  std::vector<IcpResult> icp_of_edge;
  std::size_t done = 0;
  IcpOptions pair_icp = o.icp;
  pair_icp.abandon_below_fitness = o.min_overlap;  // a pair that pairs less at a coarse level is no edge
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t k = 0; k < std::int64_t(result.pairs.size()); ++k) {
    if (progress.IsCancelRequested()) continue;
    PairReport& p = result.pairs[k];
    const PreparedFrame &target = prepared[p.i], &source = prepared[p.j];
    IcpResult icp;
    bool worth = false;
    // A turntable's seed first (turntable_seed.h); the features where it does not hold.
    if (const auto seed = PairSeed(o.turntable, p.i, p.j)) {
      icp = RefineIcpPrepared(source.target_ptrs, target.target_ptrs, *seed, pair_icp);
      worth = p.seeded =
          icp.fitness >= o.min_overlap && SeedHeld(*seed, icp.target_from_source, target.coarse->cloud, *o.turntable);
    }
    if (!worth) {
      const GlobalAlignment g = AlignGlobally(source.coarse->cloud, source.features, target.coarse->cloud,
                                              target.features, target.coarse->tree, o.global);
      p.matches = g.matches, p.inliers = g.inliers;
      // A sample that overlaps little is no pair worth refining (most pairs of a scan around an
      // object see different sides).
      worth = g.found && g.fitness >= 0.5 * o.min_overlap;
      if (worth) icp = RefineIcpPrepared(source.target_ptrs, target.target_ptrs, g.target_from_source, pair_icp);
    }
    const double agreement = worth ? ColorAgreement(source, target, icp.target_from_source, o) : 0.0;
    std::lock_guard guard(lock);
    p.fitness = icp.fitness, p.rms_mm = icp.rms_mm, p.color_rms = icp.color_rms, p.color_agreement = agreement;
    p.target_from_source = icp.target_from_source;
    p.color_agreement_limit = ColorAgreementLimit(source, target, o);
    p.rms_limit_mm = EdgeRmsLimit(source, target, o);
    if (worth && Acceptable(icp, p, o, o.min_overlap)) {
      p.accepted = true;
      edges.push_back(EdgeOf(p, icp));
      icp_of_edge.push_back(icp);
    }
    ++done;
    progress.Report("pairs (" + std::to_string(done) + " of " + std::to_string(result.pairs.size()) + ", last RMS " +
                        std::to_string(icp.rms_mm).substr(0, 6) + " mm)",
                    done, result.pairs.size());
  }
  if (progress.IsCancelRequested()) return result.cancelled = true, result;

  result.seconds_pairs = SecondsSince(stage_start);
  stage_start = Clock::now();
  PoseGraphOptions graph_options = o.graph;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : prepared[0].coarse->cloud.positions_mm) centre += p.cast<double>();
  if (!prepared[0].coarse->cloud.empty()) centre /= double(prepared[0].coarse->cloud.size());
  graph_options.centre_mm = centre;
  graph_options.anchor = 0;
  if (o.on_poses)
    graph_options.on_iteration = [&](const std::vector<Eigen::Isometry3d>& poses, const std::vector<bool>& connected) {
      o.on_poses({"pose graph", &objects, poses, connected});
    };
  auto solve_these = [&](std::vector<PoseGraphEdge>& graph_edges, const std::vector<IcpResult>& icps) {
    PruneByTriangles(&graph_edges, graph_options);
    for (std::size_t e = 0; e < graph_edges.size(); ++e) graph_edges[e].weight += icps[e].fitness;  // ties: the larger overlap
    std::vector<double> weights;
    for (const auto& e : graph_edges) weights.push_back(e.weight);
    std::vector<bool> connected;
    const auto initial = SpanningTreePoses(n, graph_edges, weights, graph_options.anchor, &connected);
    if (o.on_poses) o.on_poses({"initial alignment", &objects, initial, connected});
    std::vector<std::pair<int, int>> held;  // consecutive frames whose turntable seed held: priors
    for (const PairReport& p : result.pairs)
      if (p.seeded && p.accepted && p.j == p.i + 1) held.push_back({p.i, p.j});
    return OptimizeWithTurntablePriors(initial, &graph_edges, graph_options, o.turntable, held);
  };
  auto solve = [&] { return solve_these(edges, icp_of_edge); };
  progress.Report("pose graph", 0, 1);
  result.graph = solve();
  // Rivals the graph could not tell apart (ResolveGrossConflicts): each is tried alone, and the
  // one whose placement lets clearly more of the other pairs join as loop closures stays.
  std::vector<RivalTrial> trials;
  for (std::size_t c = 0; c < edges.size() && result.graph.edges_ambiguous > 0; ++c) {
    if (!edges[c].ambiguous) continue;
    RivalTrial t{{}, {}, result.pairs, 0};
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (k == c || !edges[k].ambiguous) t.edges.push_back(edges[k]), t.icp_of_edge.push_back(icp_of_edge[k]);
    for (auto& e : t.edges) e.kept = true;
    const PoseGraphResult graph = solve_these(t.edges, t.icp_of_edge);
    const std::size_t before = t.edges.size();
    const bool rival_kept = std::any_of(t.edges.begin(), t.edges.end(), [&](const PoseGraphEdge& e) {
      return e.kept && e.i == edges[c].i && e.j == edges[c].j;
    });
    if (rival_kept)
      AddPredictedEdges(prepared, o, graph, &t.pairs, &t.edges, &t.icp_of_edge, o.min_overlap, progress);
    t.closures = int(t.edges.size() - before);
    trials.push_back(std::move(t));
  }
  if (RivalTrial* best = ClearWinner(&trials, o.min_rival_closure_margin)) {
    edges = std::move(best->edges), icp_of_edge = std::move(best->icp_of_edge), result.pairs = std::move(best->pairs);
  } else {
    AddPredictedEdges(prepared, o, result.graph, &result.pairs, &edges, &icp_of_edge, o.min_overlap, progress);
  }
  for (auto& e : edges) e.kept = true;  // every edge gets a fresh say in the final solve
  progress.Report("pose graph", 0, 1);
  result.graph = solve();
  if (o.weak_link_min_overlap > 0 && o.weak_link_min_overlap < o.min_overlap) {
    AddPredictedEdges(prepared, o, result.graph, &result.pairs, &edges, &icp_of_edge, o.weak_link_min_overlap, progress);
    for (auto& e : edges) e.kept = true;
    progress.Report("pose graph", 0, 1);
    result.graph = solve();
  }

  result.seconds_graph = SecondsSince(stage_start);
  result.model_from_frame = result.graph.model_from_frame;
  result.registered = result.graph.connected;
  result.rms_mm.assign(n, 0.0);
  std::vector<int> edge_count(n, 0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (auto& p : result.pairs)
      if (p.i == edges[e].i && p.j == edges[e].j) p.kept = edges[e].kept;
    if (!edges[e].kept) continue;
    for (const int f : {edges[e].i, edges[e].j}) result.rms_mm[f] += icp_of_edge[e].rms_mm, ++edge_count[f];
  }
  std::string missing;
  for (int f = 0; f < n; ++f) {
    if (edge_count[f] > 0) result.rms_mm[f] /= edge_count[f];
    if (!result.registered[f]) missing += (missing.empty() ? "" : ", ") + (f < int(names.size()) ? names[f] : std::to_string(f));
  }
  if (!missing.empty()) result.message = "not registered (no reliable overlap with the others): " + missing;
  if (!missing.empty() && result.graph.edges_ambiguous > 0)  // ResolveGrossConflicts (pose_graph.h)
    result.message += " (" + std::to_string(result.graph.edges_ambiguous) +
                      " pairs that would have joined them disagree grossly, e.g. by a half turn, and none is more "
                      "reliable: left out rather than placed wrongly)";
  if (o.turntable) {
    std::vector<std::pair<int, int>> held;
    for (const PairReport& p : result.pairs)
      if (p.seeded && p.accepted) held.push_back({p.i, p.j});
    result.turntable_warning = TurntableSeedWarning(n, held);
  }
  result.objects = std::move(objects);
  progress.Report("registered", 1, 1);
  return result;
}

}  // namespace colorscan::core
