// The projection onto robust local planes (core/fusion/surface_projection.h) on surfaces with
// known answers: noisy planes and spheres come out closer to the truth than their samples,
// without bias, far-off samples do not pull the fit, and fusion of noisy frames beats a frame.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/errors.h"
#include "core/fusion/cloud_fusion.h"
#include "core/fusion/surface_projection.h"

namespace colorscan::core {
namespace {

// Samples of the plane z = 0 on a grid of `spacing_mm` over a square of `half_mm`, with
// Gaussian depth noise.
std::vector<Eigen::Vector3f> NoisyPlane(float half_mm, float spacing_mm, float sigma_mm, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> noise(0, sigma_mm);
  std::vector<Eigen::Vector3f> points;
  for (float x = -half_mm; x <= half_mm; x += spacing_mm)
    for (float y = -half_mm; y <= half_mm; y += spacing_mm) points.emplace_back(x, y, noise(generator));
  return points;
}

// Samples of the sphere of radius r about the origin (its upper cap), with radial noise.
std::vector<Eigen::Vector3f> NoisySphereCap(float radius_mm, int count, float sigma_mm, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> noise(0, sigma_mm);
  std::uniform_real_distribution<float> uniform(0, 1);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < count; ++i) {
    const float z = 0.5f + 0.5f * uniform(generator), phi = 2 * float(M_PI) * uniform(generator);
    const float s = std::sqrt(1 - z * z);
    points.push_back((radius_mm + noise(generator)) * Eigen::Vector3f(s * std::cos(phi), s * std::sin(phi), z));
  }
  return points;
}

// RMS and mean of z over the points within `half_mm` of the centre (away from the borders).
std::pair<double, double> HeightRmsAndMean(const std::vector<Eigen::Vector3f>& points, float half_mm) {
  double sq = 0, sum = 0;
  int n = 0;
  for (const auto& p : points)
    if (std::abs(p.x()) < half_mm && std::abs(p.y()) < half_mm) sq += double(p.z()) * p.z(), sum += p.z(), ++n;
  return {std::sqrt(sq / n), sum / n};
}

TEST(SurfaceProjection, BringsANoisyPlaneFarCloserThanItsSamples) {
  const float sigma = 0.05f;
  const std::vector<Eigen::Vector3f> samples = NoisyPlane(8, 0.1f, sigma, 1);
  const std::vector<Eigen::Vector3f> queries = NoisyPlane(6, 0.3f, sigma, 2);
  const SurfaceProjection p = ProjectOntoLocalSurface(queries, PointTree(samples), {});
  EXPECT_EQ(p.fitted, queries.size());
  const auto [before_rms, before_mean] = HeightRmsAndMean(queries, 6);
  const auto [after_rms, after_mean] = HeightRmsAndMean(p.positions_mm, 6);
  EXPECT_NEAR(before_rms, sigma, 0.005);
  // About 200 samples within 0.8 mm; under the falloff about a third count fully: sigma / 8.
  EXPECT_LT(after_rms, 0.25 * sigma);
  EXPECT_LT(std::abs(after_mean), 0.005);
  for (const auto& n : p.normals) EXPECT_GT(std::abs(n.z()), 0.99f);
}

TEST(SurfaceProjection, KeepsASphereItsRadius) {
  const float radius = 20, sigma = 0.05f;
  const std::vector<Eigen::Vector3f> samples = NoisySphereCap(radius, 400000, sigma, 3);
  const std::vector<Eigen::Vector3f> queries = NoisySphereCap(radius, 2000, sigma, 4);
  const SurfaceProjection p = ProjectOntoLocalSurface(queries, PointTree(samples), {});
  double sq = 0, sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    if (queries[i].z() < 0.55f * radius) continue;  // away from the cap's rim
    const double error = p.positions_mm[i].norm() - radius;
    sq += error * error, sum += error, ++n;
  }
  ASSERT_GT(n, 1500);
  EXPECT_LT(std::sqrt(sq / n), 0.4 * sigma);
  // A plane through a curved neighbourhood sits about kappa r^2 / 8 = 0.004 mm inside it.
  EXPECT_LT(std::abs(sum / n), 0.008);
}

TEST(SurfaceProjection, SamplesFarOffTheSurfaceDoNotPullTheFit) {
  std::vector<Eigen::Vector3f> samples = NoisyPlane(8, 0.1f, 0.02f, 5);
  for (std::size_t i = 0; i < samples.size(); i += 10) samples[i].z() += 0.5f;  // 10 % stray samples
  const std::vector<Eigen::Vector3f> queries = NoisyPlane(6, 0.3f, 0.0f, 6);
  SurfaceProjectionOptions plain;
  plain.robust_iterations = 0;
  const auto [plain_rms, plain_mean] = HeightRmsAndMean(ProjectOntoLocalSurface(queries, PointTree(samples), {}, plain).positions_mm, 6);
  const auto [robust_rms, robust_mean] = HeightRmsAndMean(ProjectOntoLocalSurface(queries, PointTree(samples), {}).positions_mm, 6);
  // The plain fit averages the strays in (their falloff weight, 0.5 mm off the query, is
  // about a third of an on-plane sample's, so the bias is 0.01-0.015 mm rather than 0.05).
  EXPECT_GT(plain_mean, 0.008);
  EXPECT_LT(std::abs(robust_mean), 0.002);
  EXPECT_LT(robust_rms, 0.01);
}

TEST(SurfaceProjection, LeavesAPointWhoseNeighboursLieOnOneLine) {
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 40; ++i) line.emplace_back(0.05f * i - 1, 0, 0);
  const std::vector<Eigen::Vector3f> queries = {{0, 0, 0.2f}};
  const SurfaceProjection p = ProjectOntoLocalSurface(queries, PointTree(line), {});
  EXPECT_EQ(p.fitted, 0u);
  EXPECT_EQ(p.positions_mm[0], queries[0]);
}

TEST(SurfaceProjection, RefusesBadOptionsAndWeightsByName) {
  SurfaceProjectionOptions o;
  o.radius_mm = 0;
  EXPECT_NE(o.Validate().find("radius_mm"), std::string::npos);
  EXPECT_THROW(ProjectOntoLocalSurface({}, PointTree({}), {}, o), InputError);
  EXPECT_THROW(ProjectOntoLocalSurface({}, PointTree({{0, 0, 0}}), {1.0f, 2.0f}), InputError);
}

TEST(CloudFusion, ModelOfNoisyFramesIsCloserThanAnyFrame) {
  const float sigma = 0.05f;
  std::vector<PointCloud> clouds(3);
  for (unsigned f = 0; f < clouds.size(); ++f) clouds[f].positions_mm = NoisyPlane(8, 0.12f, sigma, 10 + f);
  std::vector<FusionFrame> frames;
  for (const auto& c : clouds) frames.push_back({&c, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, 300)});
  CloudFusionOptions without;
  without.project_onto_surface = false;
  const auto [voxel_rms, voxel_mean] = HeightRmsAndMean(FuseClouds(frames, without).cloud.positions_mm, 6);
  const auto [model_rms, model_mean] = HeightRmsAndMean(FuseClouds(frames).cloud.positions_mm, 6);
  EXPECT_GT(voxel_rms, 0.5 * sigma);  // the voxel averages alone: a few points each
  EXPECT_LT(model_rms, 0.2 * sigma);
  EXPECT_LT(std::abs(model_mean), 0.005);
}

}  // namespace
}  // namespace colorscan::core
