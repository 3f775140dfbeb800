#include "telos/models/robot/resolved_rate_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {

InputLocation command_location(std::optional<std::int64_t> tick) {
  return InputLocation("arm command", std::nullopt, std::nullopt, tick);
}

// The largest factor s <= cap with |s * qdot_i| <= max_speed_i for every joint.
double joint_speed_scale(const Joints& qdot, const Joints& max_speed, double cap) {
  double s = cap;
  for (int i = 0; i < 6; ++i) {
    const double a = std::abs(qdot[i]);
    if (a * s > max_speed[i]) s = max_speed[i] / a;
  }
  return s;
}

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// The LDLT factorisation of J Jᵀ + λ² I, the damped least squares' normal matrix.
Eigen::LDLT<Matrix6> normal_factor(const Jacobian& j, double lambda) {
  const Matrix6 a = j * j.transpose() + (lambda * lambda) * Matrix6::Identity();
  return a.ldlt();
}

}  // namespace

ResolvedRateController::ResolvedRateController(ResolvedRateOptions options)
    : options_(std::move(options)) {
  const JointLimits& l = options_.limits;
  const bool ok = (l.max_speed.array() > 0.0).all() && l.max_speed.allFinite() &&
                  std::isfinite(l.gripper_max_rate) && l.gripper_max_rate > 0.0 &&
                  l.j2_min < l.j2_max && l.j3_min < l.j3_max &&
                  std::isfinite(options_.max_linear_speed) && options_.max_linear_speed > 0.0 &&
                  std::isfinite(options_.max_damping) && options_.max_damping >= 0.0 &&
                  std::isfinite(options_.manipulability_threshold) &&
                  options_.manipulability_threshold > 0.0;
  if (!ok) {
    throw InputError(InputLocation("resolved-rate options"),
                     "expected positive finite speed limits, damping >= 0, a positive "
                     "manipulability threshold and j2/j3 min < max");
  }
}

bool ResolvedRateController::pivots_show_manipulability(const Joints& pivots, double w0) {
  // det(J Jᵀ) = (det J)² is the product of the pivots, rounded in another order than the LU's
  // determinant: the 4× margin on (det J)² covers both roundings many times over, and the floor
  // keeps J's smallest singular value far above rounding whatever w₀ is.
  double det = 1.0;
  for (int i = 0; i < 6; ++i) det *= pivots[i];
  return std::isfinite(det) && det >= std::max(4.0 * w0 * w0, 1e-8);
}

JointCommand ResolvedRateController::command(const ArmState& state, const ArmCommand& command,
                                             double dt_s, std::optional<std::int64_t> tick) const {
  LinkFrames frames;
  kinematics_.link_frames(state.q, &frames);
  return this->command(state, frames, command, dt_s, tick);
}

JointCommand ResolvedRateController::command(const ArmState& state, const LinkFrames& frames,
                                             const ArmCommand& command, double dt_s,
                                             std::optional<std::int64_t> tick) const {
  TELOS_CHECK(std::isfinite(dt_s) && dt_s > 0.0, "dt must be positive");
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  if (!command.twist.allFinite() || !std::isfinite(command.gripper_rate)) {
    std::ostringstream os;
    os << "expected a finite twist and gripper rate, got twist [" << command.twist.transpose()
       << "] gripper rate " << command.gripper_rate;
    throw InputError(command_location(tick), os.str());
  }

  // Solve for a unit-size copy of the twist and scale afterwards: the solve is linear, and this
  // keeps huge commands from overflowing.
  const double magnitude = command.twist.cwiseAbs().maxCoeff();
  JointCommand out;
  if (magnitude == 0.0) {
    out = finish(state, Joints::Zero(), 0.0, command.gripper_rate, dt_s);
    return out;
  }
  const Jacobian j = kinematics_.jacobian(frames);
  const Twist u = command.twist / magnitude;
  double cap = magnitude;
  const double linear = u.head<3>().norm();
  if (linear > 0.0) cap = std::min(cap, options_.max_linear_speed / linear);

  // λ from the manipulability w = |det J| (LU with partial pivoting). The undamped factor is the
  // first pass's whenever λ comes out 0, and most configurations show w ≥ w₀ by its pivots alone.
  const double w0 = options_.manipulability_threshold;
  double lambda = 0.0;
  Eigen::LDLT<Matrix6> factor = normal_factor(j, lambda);
  if (factor.info() != Eigen::Success || !pivots_show_manipulability(factor.vectorD(), w0)) {
    const double w = std::abs(j.partialPivLu().determinant());
    if (w < w0) lambda = options_.max_damping * (1.0 - w / w0);
    if (lambda != 0.0) factor = normal_factor(j, lambda);
  }
  // A bounded joint resting at a limit that the solution pushes it through is locked (its
  // column removed) and the twist solved again with the others, so that they make up for it as
  // well as they can instead of moving as if it still turned.
  Jacobian jl = j;
  Joints direction = Joints::Zero();
  bool any_locked = false;
  const JointLimits& limits = options_.limits;
  for (int pass = 0; pass < 3; ++pass) {
    if (pass > 0) factor = normal_factor(jl, lambda);
    direction = jl.transpose() * factor.solve(u);
    bool locked = false;
    for (int i = 1; i <= 2; ++i) {
      const double reach = limits.max_speed[i] * dt_s;  // one tick at full speed
      const bool low = state.q[i] - limits.lower(i) <= reach && direction[i] < 0.0;
      const bool high = limits.upper(i) - state.q[i] <= reach && direction[i] > 0.0;
      if ((low || high) && jl.col(i).squaredNorm() > 0.0) {
        jl.col(i).setZero();
        locked = true;
      }
    }
    if (!locked) break;
    any_locked = true;
  }

  out = finish(state, direction, cap, command.gripper_rate, dt_s);
  out.scale /= magnitude;  // relative to the commanded twist, not to its unit-size copy
  out.damping = lambda;
  // A locked joint is a limit changing the twist as much as a clamped one: say so.
  out.stopped_at_limit = out.stopped_at_limit || any_locked;
  // Damped least squares can still ask for a faster linear motion than allowed (when the twist
  // also rotates); and stopping a joint at its limit changes the achieved twist. Scale down.
  for (int pass = 0; pass < 2; ++pass) {
    const double v = (j.topRows<3>() * out.qdot).norm();
    if (v > options_.max_linear_speed) {
      const double s = options_.max_linear_speed / v;
      out.qdot *= s;
      out.scale *= s;
    }
  }
  return out;
}

JointCommand ResolvedRateController::limit(const ArmState& state, const Joints& qdot,
                                           double gripper_rate, double dt_s,
                                           std::optional<std::int64_t> tick) const {
  TELOS_CHECK(std::isfinite(dt_s) && dt_s > 0.0, "dt must be positive");
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  if (!qdot.allFinite() || !std::isfinite(gripper_rate)) {
    std::ostringstream os;
    os << "expected finite joint velocities and gripper rate, got [" << qdot.transpose()
       << "] gripper rate " << gripper_rate;
    throw InputError(command_location(tick), os.str());
  }
  return finish(state, qdot, 1.0, gripper_rate, dt_s);
}

JointCommand ResolvedRateController::finish(const ArmState& state, const Joints& direction,
                                            double max_scale, double gripper_rate,
                                            double dt_s) const {
  const JointLimits& l = options_.limits;
  JointCommand out;
  out.scale = joint_speed_scale(direction, l.max_speed, max_scale);
  out.qdot = out.scale * direction;
  // Rounding in the scale can leave a joint one ulp above its limit: pin it there.
  out.qdot = out.qdot.cwiseMax(-l.max_speed).cwiseMin(l.max_speed);
  for (int i = 1; i <= 2; ++i) {
    // Stop exactly at the limit: never cross it, never jump back from beyond it.
    const double up = std::max(0.0, (l.upper(i) - state.q[i]) / dt_s);
    const double down = std::min(0.0, (l.lower(i) - state.q[i]) / dt_s);
    const double clamped = std::clamp(out.qdot[i], down, up);
    if (clamped != out.qdot[i]) {
      out.qdot[i] = clamped;
      out.stopped_at_limit = true;
    }
  }
  const double g_rate = std::clamp(gripper_rate, -l.gripper_max_rate, l.gripper_max_rate);
  const double g_next = std::clamp(state.gripper + g_rate * dt_s, 0.0, 1.0);
  out.gripper_rate = std::clamp((g_next - std::clamp(state.gripper, 0.0, 1.0)) / dt_s,
                                -l.gripper_max_rate, l.gripper_max_rate);
  return out;
}

ArmState ResolvedRateController::integrate(const ArmState& state, const JointCommand& command,
                                           double dt_s) const {
  TELOS_CHECK(std::isfinite(dt_s) && dt_s > 0.0, "dt must be positive");
  TELOS_CHECK(command.qdot.allFinite() && std::isfinite(command.gripper_rate),
              "joint command must be finite");
  const JointLimits& l = options_.limits;
  ArmState next;
  next.q = state.q + command.qdot * dt_s;
  for (int i = 0; i < 6; ++i) {
    if (kContinuousJoint[static_cast<std::size_t>(i)]) {
      next.q[i] = wrap_angle(next.q[i]);
    } else if (state.q[i] >= l.lower(i) && state.q[i] <= l.upper(i)) {
      // Rounding in q + qdot dt must not step over a limit the command stopped at.
      next.q[i] = std::clamp(next.q[i], l.lower(i), l.upper(i));
    }
  }
  next.gripper =
      std::clamp(std::clamp(state.gripper, 0.0, 1.0) + command.gripper_rate * dt_s, 0.0, 1.0);
  return next;
}

ArmState ResolvedRateController::step(const ArmState& state, const ArmCommand& arm_command,
                                      double dt_s, std::optional<std::int64_t> tick) const {
  return integrate(state, command(state, arm_command, dt_s, tick), dt_s);
}

}  // namespace telos::models
