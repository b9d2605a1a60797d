#pragma once
// Features from curvature and color (the paper's section 6, step 3, and issue 5, step 2).
// Keypoints are points where the surface bends or the color changes; each gets a descriptor
// that joins local geometry and exposure-robust color:
//  - geometry: the Fast Point Feature Histogram (Rusu, Blodow and Beetz, ICRA 2009): the
//    angles (alpha, phi, theta) between the normals of neighbour pairs in a Darboux frame,
//    11 bins each, spread from each point's neighbours with 1/distance weights;
//  - color: a histogram of chromaticity (r, g over r+g+b, which a brightness change leaves
//    alone) and of luminance over the neighbourhood's mean luminance (the same), so two frames
//    taken at different exposures still match.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct FeatureOptions {
  float radius_mm = 10.0f;         // neighbourhood of a descriptor (about 5 voxels of the cloud it runs on)
  float keypoint_radius_mm = 3.0f; // a keypoint is the most salient point within this radius
  int max_keypoints = 1500;        // the most salient ones are kept
  float color_weight = 0.7f;       // weight of the color part against the geometric part (0: geometry only)
  float color_variation_weight = 4.0f;  // how much a color change counts against curvature in saliency
};

constexpr int kFpfhBins = 33;
constexpr int kChromaBins = 16;  // 4 x 4 over (r, g) chromaticity
constexpr int kLumaBins = 8;
constexpr int kDescriptorSize = kFpfhBins + kChromaBins + kLumaBins;

struct Features {
  std::vector<std::int32_t> keypoints;  // indices into the cloud
  // One row per keypoint, kDescriptorSize columns; each part sums to 1, the color part scaled
  // by color_weight.
  Eigen::MatrixXf descriptors;
};

// The cloud needs normals (EstimateNormals) and curvature; colors are used when present.
Features ComputeFeatures(const PointCloud& cloud, const FeatureOptions& options = {});

// Pairs (i, j) of keypoint rows whose descriptors are each other's nearest neighbour.
std::vector<std::pair<std::int32_t, std::int32_t>> MutualMatches(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b);

}  // namespace colorscan::core
