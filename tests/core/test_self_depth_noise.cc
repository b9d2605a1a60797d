// SelfDepthNoiseMm: a frame's own depth noise, which the ICP RMS limit of an edge is relative to
// (FrameRegistrationOptions::edge_rms_noise_factor). Known answers: a sampled plane and a sphere
// with Gaussian depth noise of a known sigma, and without noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/registration/cloud_geometry.h"
#include "core/registration/self_depth_noise.h"

namespace colorscan::core {
namespace {

// A 40 x 40 mm plane (z = 0.2 x) or a sphere cap of radius 30 mm, on a 0.3 mm grid (the finest
// ICP level's spacing), each point moved along the surface normal by N(0, sigma).
IcpTarget NoisySurface(bool sphere, double sigma_mm, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, float(sigma_mm));
  PointCloud cloud;
  for (float x = -20; x <= 20; x += 0.3f)
    for (float y = -20; y <= 20; y += 0.3f) {
      Eigen::Vector3f p, n;
      if (sphere) {
        n = Eigen::Vector3f(x, y, std::sqrt(900.0f - x * x - y * y)).normalized();
        p = 30.0f * n;
      } else {
        n = Eigen::Vector3f(-0.2f, 0, 1).normalized();
        p = Eigen::Vector3f(x, y, 0.2f * x);
      }
      cloud.positions_mm.push_back(p + noise(random) * n);
    }
  NormalOptions normals;
  normals.viewpoint_mm = Eigen::Vector3f(0, 0, 500);
  EstimateNormals(&cloud, normals);
  return IcpTarget(std::move(cloud));
}

TEST(SelfDepthNoise, MeasuresTheNoiseAddedAlongTheNormal) {
  for (const bool sphere : {false, true})
    for (const double sigma : {0.02, 0.05}) {
      const double measured = SelfDepthNoiseMm(NoisySurface(sphere, sigma, 7));
      // The neighbours' centroid carries their own noise (sigma / sqrt(12)) too: about 4 % more.
      EXPECT_NEAR(measured, sigma, 0.15 * sigma) << (sphere ? "sphere" : "plane") << " sigma " << sigma;
    }
}

TEST(SelfDepthNoise, IsSmallOnANoiseFreeSurface) {
  EXPECT_LT(SelfDepthNoiseMm(NoisySurface(false, 0.0, 1)), 0.001);
  // On the sphere the neighbours' centroid lies about r^2 / 2R off the tangent plane (r their
  // distance, wider towards the rim where the grid's points spread on the surface): a fifth of
  // the speckle at most, so the edge limit it sets stays max_edge_rms_mm on noise-free frames.
  EXPECT_LT(SelfDepthNoiseMm(NoisySurface(true, 0.0, 1)), 0.01);
}

TEST(SelfDepthNoise, IsZeroWithoutNormalsOrWithTooFewPoints) {
  PointCloud few;
  for (int i = 0; i < 5; ++i) few.positions_mm.emplace_back(float(i), 0.0f, 0.0f);
  EXPECT_EQ(SelfDepthNoiseMm(IcpTarget(few)), 0.0);
}

}  // namespace
}  // namespace colorscan::core
