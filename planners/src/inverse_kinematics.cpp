#include "telos/planners/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos::planners {

namespace {

// [p_goal − p; rotation vector of R_goal Rᵀ]: the twist that closes the gap in one unit time.
Twist pose_error(const Pose& goal, const Eigen::Isometry3d& t) {
  Twist e;
  e.head<3>() = goal.position - t.translation();
  const Eigen::AngleAxisd aa(Mat3(goal.rotation() * t.linear().transpose()));
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

}  // namespace

InverseKinematics::InverseKinematics(IkOptions options) : options_(options) {
  TELOS_CHECK(options_.random_seeds >= 0 && options_.max_iterations >= 1, "bad IK options");
}

std::pair<double, double> InverseKinematics::error(const Pose& goal, const Joints& q) const {
  const Twist e = pose_error(goal, kinematics_.end_effector(q));
  return {e.head<3>().norm(), e.tail<3>().norm()};
}

std::optional<IkSolution> InverseKinematics::refine(const Pose& goal, const Joints& seed) const {
  Joints q = seed;
  models::LinkFrames frames;
  const double lambda2 = options_.damping * options_.damping;
  for (int it = 0; it < options_.max_iterations; ++it) {
    kinematics_.link_frames(q, &frames);
    const Twist e = pose_error(goal, frames[6]);
    // Converge well inside the tolerances: the last iterations are cheap and quadratic.
    if (e.head<3>().norm() < 0.05 * options_.position_tolerance_m &&
        e.tail<3>().norm() < 0.05 * options_.orientation_tolerance_rad) {
      break;
    }
    const models::Jacobian j = kinematics_.jacobian(frames);
    const Eigen::Matrix<double, 6, 6> a =
        j * j.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Joints dq = j.transpose() * a.ldlt().solve(e);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > options_.max_step_rad) dq *= options_.max_step_rad / biggest;
    q += dq;
    q[1] = std::clamp(q[1], limits_.j2_min, limits_.j2_max);
    q[2] = std::clamp(q[2], limits_.j3_min, limits_.j3_max);
  }
  q = models::wrap_joints(q);
  const auto [ep, er] = error(goal, q);
  if (!(ep <= options_.position_tolerance_m && er <= options_.orientation_tolerance_rad)) {
    return std::nullopt;
  }
  IkSolution s;
  s.q = q;
  s.position_error_m = ep;
  s.orientation_error_rad = er;
  return s;
}

IkResult InverseKinematics::solve(const Pose& goal, const Joints& start, RandomStream& rng,
                                  models::CollisionWorld* world,
                                  const models::CollisionRequest& request, double gripper) const {
  TELOS_CHECK(
      goal.position.allFinite() && goal.orientation.coeffs().allFinite() && start.allFinite(),
      "IK needs a finite goal and start");
  IkResult result;
  for (int k = 0; k <= options_.random_seeds; ++k) {
    Joints seed = start;
    if (k > 0) {
      for (int i = 0; i < 6; ++i) {
        seed[i] = models::kContinuousJoint[static_cast<std::size_t>(i)]
                      ? rng.uniform(0.0, 2.0 * std::numbers::pi)
                      : rng.uniform(limits_.lower(i), limits_.upper(i));
      }
    }
    ++result.seeds_tried;
    std::optional<IkSolution> s = refine(goal, seed);
    if (!s) continue;
    ++result.converged;
    const bool duplicate =
        std::any_of(result.solutions.begin(), result.solutions.end(), [&](const IkSolution& other) {
          return models::joint_difference(other.q, s->q).norm() < options_.distinct_rad;
        });
    if (duplicate) continue;
    if (world != nullptr && world->collide(models::ArmState{s->q, gripper}, request).in_collision) {
      ++result.in_collision;
      continue;
    }
    s->distance_to_start = models::joint_difference(s->q, start).norm();
    result.solutions.push_back(*s);
  }
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const IkSolution& a, const IkSolution& b) {
                     return a.distance_to_start < b.distance_to_start;
                   });
  return result;
}

}  // namespace telos::planners
