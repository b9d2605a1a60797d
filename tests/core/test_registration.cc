// Registration on synthetic views with known answers: Kabsch, normals and curvature, features
// that survive a brightness change, initial alignment from any rotation (a flip included),
// ICP to the floor the figures need, pose-graph pruning of a wrong edge and of a half-turned
// bridge between two groups of frames, support removal.
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/features.h"
#include "core/registration/global_alignment.h"
#include "core/registration/icp.h"
#include "core/registration/kabsch.h"
#include "core/registration/local_quadric.h"
#include "core/registration/point_tree.h"
#include "core/registration/pose_graph.h"
#include "core/registration/support_removal.h"
#include "tests/core/registration_fixtures.h"

namespace colorscan::core {
namespace {

using testing_support::Pose;
using testing_support::ViewOf;

double AngleBetweenDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return RotationAngleDeg(a.inverse() * b); }

TEST(Kabsch, RecoversAKnownTransformExactly) {
  const Eigen::Isometry3d truth = Pose(137, {0.3, -1, 0.5}, {12, -40, 7});
  std::vector<Eigen::Vector3d> s = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}, {3, 4, 30}, {-7, 2, 1}}, t;
  for (const auto& p : s) t.push_back(truth * p);
  bool ok = false;
  const Eigen::Isometry3d found = Kabsch(s, t, nullptr, &ok);
  ASSERT_TRUE(ok);
  EXPECT_LT((found.matrix() - truth.matrix()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Kabsch, RefusesCollinearPoints) {
  bool ok = true;
  Kabsch({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, nullptr, &ok);
  EXPECT_FALSE(ok);
}

TEST(EstimateNormals, SphereNormalsAreRadialAndFaceTheViewpoint) {
  const TriangleMesh sphere = hw::sim::MakeSphere({0, 0, 0}, 20, 60, {200, 200, 200});
  PointCloud cloud = ViewOf(sphere, {0, 0, 1}, 0.8f, 0.0f, 1);
  EstimateNormals(&cloud, {16, Eigen::Vector3f(0, 0, 500)});
  double worst_deg = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 7)
    worst_deg = std::max(worst_deg, std::acos(std::min(1.0f, cloud.normals[i].dot(cloud.positions_mm[i].normalized()))) * 180 / M_PI);
  EXPECT_LT(worst_deg, 3.0);
}

TEST(EstimateNormals, CurvatureIsZeroOnAPlaneAndPositiveOnASphere) {
  PointCloud plane = ViewOf(hw::sim::MakeRectangle({0, 0, 0}, {40, 0, 0}, {0, 40, 0}, 10, 10, {100, 100, 100}),
                            {0, 0, 1}, 0.5f, 0.0f, 1);
  EstimateNormals(&plane);
  PointCloud sphere = ViewOf(hw::sim::MakeSphere({0, 0, 0}, 5, 60, {200, 200, 200}), {0, 0, 1}, 0.3f, 0.0f, 1);
  EstimateNormals(&sphere);
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(plane.curvature), 1e-7f);
  EXPECT_GT(median(sphere.curvature), 1e-5f);
}

TEST(Features, DescriptorsDoNotChangeWithBrightness) {
  const TriangleMesh figurine = hw::sim::MakeFigurine();
  PointCloud bright = VoxelDownsample(ViewOf(figurine, {1, 0, 0.3f}, 0.7f, 0.0f, 3), 2.0f);
  EstimateNormals(&bright);
  PointCloud dim = bright;
  for (auto& c : dim.colors)
    for (auto& v : c) v = std::uint8_t(v * 0.6f);
  const Features a = ComputeFeatures(bright), b = ComputeFeatures(dim);
  ASSERT_GT(a.keypoints.size(), 50u);
  // The same surface at 0.6x the exposure: keypoints matched by descriptor are the same points.
  const auto matches = MutualMatches(a.descriptors, b.descriptors);
  int same = 0;
  for (const auto& [i, j] : matches) same += a.keypoints[i] == b.keypoints[j];
  EXPECT_GT(matches.size(), a.keypoints.size() / 2);
  EXPECT_GT(same, int(0.9 * double(matches.size())));
}

// Two views of the figurine 70 degrees apart, the second also flipped upside down and moved.
class PairAlignment : public ::testing::Test {
 protected:
  void SetUp() override {
    const TriangleMesh figurine = hw::sim::MakeFigurine();
    target_full_ = ViewOf(figurine, {1, 0, 0.2f}, 0.4f, 0.02f, 1);
    const Eigen::Isometry3d object_view2 = Pose(70, {0, 0, 1}, {0, 0, 0});
    // The second view sees the object turned by 70 degrees: points of the turned view, then
    // moved (flipped) into the second frame's coordinates.
    PointCloud view2 = ViewOf(figurine, (object_view2.linear() * Eigen::Vector3d(1, 0, 0.2)).cast<float>(), 0.4f, 0.02f, 2);
    frame2_from_object_ = Pose(180, {1, 0.2, 0}, {30, -20, 55}) * Pose(25, {0, 0, 1}, {0, 0, 0});
    source_full_ = Transformed(view2, frame2_from_object_);
    for (auto& c : source_full_.colors)  // the second frame is darker
      for (auto& v : c) v = std::uint8_t(v * 0.75f);
    EstimateNormals(&target_full_, {16, Eigen::Vector3f(500, 0, 100)});
    EstimateNormals(&source_full_, {16, (frame2_from_object_ * Eigen::Vector3d(500, 0, 100)).cast<float>()});
    // target (object) from source (frame 2)
    truth_ = frame2_from_object_.inverse();
  }
  PointCloud target_full_, source_full_;
  Eigen::Isometry3d frame2_from_object_, truth_;
};

TEST_F(PairAlignment, InitialAlignmentFindsAFlippedPoseWithinAFewDegrees) {
  PointCloud s = VoxelDownsample(source_full_, 2.0f), t = VoxelDownsample(target_full_, 2.0f);
  EstimateNormals(&s, {16, (frame2_from_object_ * Eigen::Vector3d(500, 0, 100)).cast<float>()});
  EstimateNormals(&t, {16, Eigen::Vector3f(500, 0, 100)});
  const PointTree tree(t.positions_mm);
  const GlobalAlignment g = AlignGlobally(s, ComputeFeatures(s), t, ComputeFeatures(t), tree);
  ASSERT_TRUE(g.found);
  EXPECT_LT(AngleBetweenDeg(g.target_from_source, truth_), 5.0);
  EXPECT_LT(TranslationAtMm(g.target_from_source.inverse() * truth_, Eigen::Vector3d(0, 0, 0)), 5.0);
}

TEST_F(PairAlignment, IcpFromTheInitialAlignmentReachesTheFloor) {
  // Start 3 degrees and 2 mm off, as an initial alignment leaves it.
  const Eigen::Isometry3d start = Pose(3, {1, 1, 0}, {2, 0, -1}) * truth_;
  const IcpResult r = RefineIcp(source_full_, target_full_, start);
  EXPECT_LT(AngleBetweenDeg(r.target_from_source, truth_), 0.05);
  EXPECT_LT(TranslationAtMm(r.target_from_source * truth_.inverse(), Eigen::Vector3d(0, 0, 0)), 0.05);
  EXPECT_GT(r.fitness, 0.3);
  EXPECT_LT(r.rms_mm, 0.06);
  EXPECT_NEAR(r.gain, 1 / 0.75, 0.05);  // the photometric term's exposure gain
}

// A cap of an exact sphere (radius 25 mm, 0.5 mm grid): a point on the sphere 0.3 mm beside a
// sample lies d^2 / 2R = 1.8 micrometres below that sample's tangent plane, but on its quadric;
// a point 10 micrometres outside the sphere is 10 micrometres from the quadric.
TEST(LocalQuadric, MeasuresTheDistanceToTheCurvedSurfaceNotToItsTangentPlane) {
  const double radius_mm = 25;
  PointCloud cap;
  for (double x = -8; x <= 8; x += 0.5)
    for (double y = -8; y <= 8; y += 0.5)
      cap.positions_mm.push_back((radius_mm * Eigen::Vector3d(x, y, radius_mm).normalized()).cast<float>());
  EstimateNormals(&cap, {16, Eigen::Vector3f(0, 0, 500)});
  const PointTree tree(cap.positions_mm);
  const std::vector<LocalQuadric> quadrics = FitLocalQuadrics(cap, tree);
  float d2 = 0;
  const std::int32_t q = tree.Nearest(Eigen::Vector3f(1.0f, 1.0f, 25.0f), &d2);
  ASSERT_GE(q, 0);
  const Eigen::Vector3d qp = cap.positions_mm[q].cast<double>(), n = cap.normals[q].cast<double>();
  const Eigen::Vector3d beside = radius_mm * (qp + 0.3 * n.cross(Eigen::Vector3d::UnitX()).normalized()).normalized();
  Eigen::Vector3d gradient;
  // For scale: the point lies that far below the true tangent plane at q (the estimated normal
  // is tilted a little; the quadric's linear terms take that up).
  EXPECT_NEAR(qp.normalized().dot(beside - qp), -0.3 * 0.3 / (2 * radius_mm), 2e-4);
  EXPECT_NEAR(QuadricResidual(quadrics[q], qp, n, beside, &gradient), 0.0, 2e-4);
  EXPECT_NEAR(QuadricResidual(quadrics[q], qp, n, beside * (1 + 0.01 / radius_mm), &gradient), 0.01, 3e-4);
  EXPECT_GT(gradient.normalized().dot(beside.normalized()), 0.999);  // along the sphere's normal there
}

TEST(PoseGraph, ClosesTheLoopAndDropsAWrongEdge) {
  // Five frames around a loop, exact relative poses but one edge 10 degrees wrong.
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < 5; ++k) truth.push_back(Pose(72.0 * k, {0, 0, 1}, {5.0 * k, 0, 0}));
  std::vector<PoseGraphEdge> edges;
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) {
      PoseGraphEdge e;
      e.i = i, e.j = j;
      e.i_from_j = truth[i].inverse() * truth[j];
      e.information = Eigen::Matrix<double, 6, 6>::Identity() * 1000;
      if (i == 1 && j == 3) e.i_from_j = Pose(10, {1, 0, 0}, {0, 0, 0}) * e.i_from_j, e.information *= 50;
      edges.push_back(e);
    }
  EXPECT_EQ(PruneByTriangles(&edges, {}), 1);
  for (const auto& e : edges) EXPECT_EQ(e.kept, !(e.i == 1 && e.j == 3));
  std::vector<double> weights;
  for (const auto& e : edges) weights.push_back(e.weight);
  std::vector<bool> connected;
  const std::vector<Eigen::Isometry3d> start = SpanningTreePoses(5, edges, weights, 0, &connected);
  const PoseGraphResult r = OptimizePoseGraph(start, &edges);
  EXPECT_EQ(r.edges_dropped, 1);  // the one the triangles dropped; the solve agrees with every other
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(r.connected[k]);
    EXPECT_LT(AngleBetweenDeg(r.model_from_frame[k], truth[k]), 1e-4) << "frame " << k;
  }
}

// Two groups of frames, each tied together by exact edges (every pair: consistent triangles),
// joined by a right bridge 0-4 and a bridge 2-6 that is a half turn off (the pebble seed 1 case,
// docs/merging.md "Two links that disagree by a half turn"), the half turn with far more
// information, so a least-squares compromise would side with it.
struct TwoGroups {
  std::vector<Eigen::Isometry3d> truth;
  std::vector<PoseGraphEdge> edges;
  TwoGroups() {
    for (int k = 0; k < 8; ++k) truth.push_back(Pose(45.0 * k, {0, 0, 1}, {3.0 * k, 0, 0}));
    for (int g = 0; g < 8; g += 4)
      for (int i = g; i < g + 4; ++i)
        for (int j = i + 1; j < g + 4; ++j) Add(i, j, Eigen::Isometry3d::Identity(), 1000);
    Add(0, 4, Eigen::Isometry3d::Identity(), 1000);
    Add(2, 6, Pose(180, {1, 0, 0}, {0, 0, 0}), 50000);
  }
  void Add(int i, int j, const Eigen::Isometry3d& error, double information) {
    PoseGraphEdge e;
    e.i = i, e.j = j;
    e.i_from_j = error * truth[i].inverse() * truth[j];
    e.information = Eigen::Matrix<double, 6, 6>::Identity() * information;
    edges.push_back(e);
  }
  PoseGraphResult Solve() {
    PruneByTriangles(&edges, {});
    std::vector<double> weights;
    for (const auto& e : edges) weights.push_back(e.weight);
    std::vector<bool> connected;
    return OptimizePoseGraph(SpanningTreePoses(8, edges, weights, 0, &connected), &edges);
  }
  bool Kept(int i, int j) const {
    for (const auto& e : edges)
      if (e.i == i && e.j == j) return e.kept;
    return false;
  }
};

TEST(PoseGraph, TwoBridgesThatDisagreeByAHalfTurnAndCannotBeToldApartLeaveTheFramesUnregistered) {
  TwoGroups g;  // neither bridge closes a triangle: the same weight
  const PoseGraphResult r = g.Solve();
  EXPECT_FALSE(g.Kept(0, 4));
  EXPECT_FALSE(g.Kept(2, 6));
  EXPECT_EQ(r.edges_ambiguous, 2);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(r.connected[k], k < 4) << "frame " << k;
    if (k < 4) {
      EXPECT_LT(AngleBetweenDeg(r.model_from_frame[k], g.truth[k]), 1e-4) << "frame " << k;
    }
  }
}

TEST(PoseGraph, TheBridgeWithConsistentTrianglesWinsOverAHalfTurn) {
  TwoGroups g;
  g.Add(1, 4, Eigen::Isometry3d::Identity(), 1000);  // the right bridge now closes triangle 0-1-4
  const PoseGraphResult r = g.Solve();
  EXPECT_TRUE(g.Kept(0, 4));
  EXPECT_FALSE(g.Kept(2, 6));
  EXPECT_EQ(r.edges_ambiguous, 0);
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(r.connected[k]) << "frame " << k;
    EXPECT_LT(AngleBetweenDeg(r.model_from_frame[k], g.truth[k]), 1e-4) << "frame " << k;
  }
}

TEST(SupportRemoval, RemovesTheStaticPlinthAndKeepsTheMovingObject) {
  const TriangleMesh figurine = hw::sim::MakeFigurine();
  const PointCloud plinth = ViewOf(hw::sim::MakeRectangle({-80, -80, 0}, {160, 0, 0}, {0, 160, 0}, 40, 40, {90, 90, 90}),
                                   {0, 0, 1}, 0.5f, 0.01f, 9);
  std::vector<PointCloud> frames;
  std::vector<std::size_t> object_points;
  for (int f = 0; f < 4; ++f) {
    // The object turned by 50 degrees a frame, tilted a little and moved a few mm as an operator
    // puts it back, resting on z = 0 (its lowest point). (Turned exactly about its own axis, a
    // body of revolution would look static: docs/merging.md.)
    const Eigen::Isometry3d pose = Pose(4.0 * f, {1, 1, 0}, {2.0 * f, -1.5 * f, 0}) * Pose(50.0 * f, {0, 0, 1}, {0, 0, 0});
    PointCloud object = Transformed(ViewOf(figurine, (pose.linear().transpose() * Eigen::Vector3d(1, 0.3, 0.6)).cast<float>(), 0.5f, 0.01f, f), pose);
    float lowest = 1e9f;
    for (const auto& p : figurine.vertices_mm) lowest = std::min(lowest, (pose.cast<float>() * p).z());
    for (auto& p : object.positions_mm) p.z() -= lowest;
    object_points.push_back(object.size());
    PointCloud frame = object;
    frame.positions_mm.insert(frame.positions_mm.end(), plinth.positions_mm.begin(), plinth.positions_mm.end());
    frame.colors.insert(frame.colors.end(), plinth.colors.begin(), plinth.colors.end());
    frames.push_back(frame);
  }
  const SupportModel model = RemoveSupport(&frames);
  ASSERT_TRUE(model.plane.has_value());
  EXPECT_NEAR(std::abs((*model.plane)(2)), 1.0, 1e-3);
  for (int f = 0; f < 4; ++f) {
    std::size_t low = 0;
    for (const auto& p : frames[f].positions_mm) low += p.z() < 0.4f;
    EXPECT_EQ(low, 0u) << "frame " << f;  // nothing of the plinth left
    // Parts of the object that land where they were in most other frames look static too:
    // up to a sixth of a frame in this synthetic case (no occlusion, small moves between
    // frames). On the simulated rig's scans the model still covers 98 % of the surface the
    // frames saw (test_merge_end_to_end).
    EXPECT_GT(frames[f].size(), std::size_t(0.8 * object_points[f])) << "frame " << f;
    EXPECT_LE(frames[f].size(), object_points[f]);
  }
}

TEST(SupportRemoval, RefusesAnInvalidOption) {
  std::vector<PointCloud> frames(3);
  SupportRemovalOptions o;
  o.static_share = 0;
  EXPECT_THROW(RemoveSupport(&frames, o), InputError);
}

}  // namespace
}  // namespace colorscan::core
