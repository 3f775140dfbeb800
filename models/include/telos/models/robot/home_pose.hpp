#pragma once

#include <array>

#include "telos/core/eigen.hpp"

namespace telos::models {

/// The Kinova home configuration of the MICO (rad, physical actuator angles j1…j6): where the
/// driver parks the arm and where a scenario starts unless it says otherwise. Forward kinematics
/// put the end effector at (0.2149, −0.2036, 0.4187) m there.
inline constexpr std::array<double, 6> kHomePose = {4.80469, 2.92482, 1.002,
                                                    4.20319, 1.4458,  1.3233};

/// `kHomePose` as a joint vector.
[[nodiscard]] inline Joints home_joints() { return Eigen::Map<const Joints>(kHomePose.data()); }

}  // namespace telos::models
