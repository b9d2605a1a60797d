#pragma once
// How far a frame's own points scatter across its surface: the depth noise (speckle, issue 3's
// simulated rig: about 0.05 mm at f/4) below which no pair of frames can fit, so the ICP RMS an
// edge may have is relative to it (FrameRegistrationOptions::edge_rms_noise_factor).

#include "core/registration/icp.h"

namespace colorscan::core {

// A robust RMS (1.4826 x the median absolute value) of the distances from a cloud's points
// (every fourth one) to the plane through the centroid of their `neighbours` nearest other
// points, along the point's normal. On a noise-free surface it is the sampling's and the
// curvature's small share; on a noisy one it is about the noise itself. 0 for a cloud with
// fewer points than a neighbourhood or without normals.
double SelfDepthNoiseMm(const IcpTarget& cloud, int neighbours = 12);

}  // namespace colorscan::core
