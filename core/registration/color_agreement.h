#pragma once
// How well two frames' colors agree where they overlap: the test that tells a flipped match
// of a nearly symmetric object from the right one (issue 5, step 5; docs/merging.md, "The
// nearly symmetric pebble and the dark vase"). A half turn of the pebble fits the geometry as
// well as the right pose, only the paint tells them apart, and a point agrees when any of its
// nearest partners agrees: on a paint border the nearest target point may lie across it, the
// more often the sparser the frames' points, so a right pair of a sparse scan would otherwise
// disagree about as often as a wrong pair of a dense one.

#include <Eigen/Geometry>

#include "core/registration/icp.h"

namespace colorscan::core {

// The share of the source's points (every second one) within reach_mm of the target whose
// color agrees (ColorsAgree, one exposure gain for the pair) with one of their `neighbours`
// nearest target points within reach_mm. 1 without colors, 0 without overlap.
double NeighbourhoodColorAgreement(const IcpTarget& source, const IcpTarget& target,
                                   const Eigen::Isometry3d& target_from_source, float reach_mm, int neighbours);

// The share of a cloud's points (every second one) whose color disagrees with their nearest
// neighbour's in the same cloud: how much its colors change from one point to the next, the
// more the sparser its points and the busier its paint. Two frames can agree no better than
// that, so the agreement an edge needs is relative to it (FrameRegistrationOptions).
double SelfColorDisagreement(const IcpTarget& cloud);

}  // namespace colorscan::core
