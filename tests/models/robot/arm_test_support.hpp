#pragma once
// Shared helpers for tests of the arm: random configurations drawn from a seeded stream.

#include <cmath>
#include <numbers>

#include "telos/core/random_stream.hpp"
#include "telos/models/robot/joint_limits.hpp"

namespace telos::testing {

/// A configuration uniform over the joint ranges: continuous joints in [0, 2π), j2 and j3 within
/// their limits.
inline Joints random_configuration(RandomStream& rng, const models::JointLimits& limits = {}) {
  Joints q;
  for (int i = 0; i < 6; ++i) {
    if (models::kContinuousJoint[static_cast<std::size_t>(i)]) {
      q[i] = rng.uniform(0.0, 2.0 * std::numbers::pi);
    } else {
      q[i] = rng.uniform(limits.lower(i), limits.upper(i));
    }
  }
  return q;
}

}  // namespace telos::testing
