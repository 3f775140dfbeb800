#include "telos/planners/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::planners {

namespace {

// Sub-samples per segment used to measure its end-effector length for the speed cap.
constexpr int kLengthSamples = 16;

Pose pose_of(const Eigen::Isometry3d& t) {
  Pose p;
  p.position = t.translation();
  p.orientation = Quat(t.linear()).normalized();
  return p;
}

}  // namespace

ReferenceTrajectory::ReferenceTrajectory(std::vector<Joints> waypoints, const TimingOptions& timing,
                                         std::size_t approach_start)
    : waypoints_(std::move(waypoints)), approach_start_(approach_start), dt_(timing.dt_s) {
  TELOS_CHECK(!waypoints_.empty(), "a trajectory needs a waypoint");
  TELOS_CHECK(approach_start_ < waypoints_.size(), "approach start out of range");
  TELOS_CHECK(std::isfinite(dt_) && dt_ > 0.0, "dt must be positive");
  TELOS_CHECK(timing.velocity_scale > 0.0 && timing.velocity_scale <= 1.0,
              "velocity scale must be in (0, 1]");
  TELOS_CHECK(timing.max_linear_speed > 0.0, "linear speed cap must be positive");
  for (const Joints& q : waypoints_) TELOS_CHECK(q.allFinite(), "waypoints must be finite");
  for (Joints& q : waypoints_) q = models::wrap_joints(q);

  const models::MicoKinematics kinematics;
  const Joints speed = timing.velocity_scale * timing.limits.max_speed;
  waypoint_times_.assign(waypoints_.size(), 0.0);
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const Joints d = models::joint_difference(waypoints_[i], waypoints_[i - 1]);
    double t = (d.cwiseAbs().array() / speed.array()).maxCoeff();
    double length = 0.0;
    Vec3 prev = kinematics.end_effector(waypoints_[i - 1]).translation();
    for (int k = 1; k <= kLengthSamples; ++k) {
      const Vec3 p =
          kinematics
              .end_effector(models::interpolate_joints(waypoints_[i - 1], waypoints_[i],
                                                       static_cast<double>(k) / kLengthSamples))
              .translation();
      length += (p - prev).norm();
      prev = p;
    }
    t = std::max(t, length / timing.max_linear_speed);
    waypoint_times_[i] = waypoint_times_[i - 1] + t;
  }

  const double total = waypoint_times_.back();
  const auto ticks = static_cast<std::size_t>(std::ceil(total / dt_ - 1e-9));
  samples_.reserve(ticks + 1);
  std::size_t segment = 0;
  for (std::size_t k = 0; k <= ticks; ++k) {
    const double t = std::min(static_cast<double>(k) * dt_, total);
    while (segment + 2 < waypoints_.size() && waypoint_times_[segment + 1] <= t) ++segment;
    TrajectoryPoint p;
    p.time_s = t;
    if (waypoints_.size() == 1) {
      p.q = waypoints_[0];
    } else {
      const double span = waypoint_times_[segment + 1] - waypoint_times_[segment];
      const double f =
          span > 0.0 ? std::clamp((t - waypoint_times_[segment]) / span, 0.0, 1.0) : 1.0;
      p.q = models::interpolate_joints(waypoints_[segment], waypoints_[segment + 1], f);
    }
    if (k == ticks) p.q = waypoints_.back();
    p.end_effector = pose_of(kinematics.end_effector(p.q));
    p.arc_length_m =
        k == 0 ? 0.0
               : samples_.back().arc_length_m +
                     (p.end_effector.position - samples_.back().end_effector.position).norm();
    samples_.push_back(p);
  }
}

ReferenceTrajectory ReferenceTrajectory::restore(std::vector<Joints> waypoints,
                                                 std::vector<double> waypoint_times,
                                                 std::size_t approach_start, double dt_s,
                                                 std::vector<TrajectoryPoint> samples) {
  TELOS_CHECK(!waypoints.empty() && waypoint_times.size() == waypoints.size(),
              "one time per waypoint");
  TELOS_CHECK(approach_start < waypoints.size(), "approach start out of range");
  TELOS_CHECK(std::isfinite(dt_s) && dt_s > 0.0, "dt must be positive");
  TELOS_CHECK(waypoint_times.front() == 0.0, "the first waypoint is at time 0");
  for (std::size_t i = 1; i < waypoint_times.size(); ++i) {
    TELOS_CHECK(std::isfinite(waypoint_times[i]) && waypoint_times[i] >= waypoint_times[i - 1],
                "waypoint times must not decrease");
  }
  const double total = waypoint_times.back();
  const auto ticks = static_cast<std::size_t>(std::ceil(total / dt_s - 1e-9));
  TELOS_CHECK(samples.size() == ticks + 1, "one sample per tick");
  for (std::size_t k = 0; k < samples.size(); ++k) {
    TELOS_CHECK(samples[k].time_s == std::min(static_cast<double>(k) * dt_s, total),
                "sample k is at time min(k dt, duration)");
  }
  ReferenceTrajectory t;
  t.waypoints_ = std::move(waypoints);
  t.waypoint_times_ = std::move(waypoint_times);
  t.approach_start_ = approach_start;
  t.dt_ = dt_s;
  t.samples_ = std::move(samples);
  return t;
}

const TrajectoryPoint& ReferenceTrajectory::at_tick(std::int64_t tick) const {
  const auto last = static_cast<std::int64_t>(samples_.size()) - 1;
  return samples_[static_cast<std::size_t>(std::clamp<std::int64_t>(tick, 0, last))];
}

TrajectoryPoint ReferenceTrajectory::interpolate(std::size_t i, double fraction) const {
  if (i + 1 >= samples_.size() || fraction <= 0.0)
    return samples_[std::min(i, samples_.size() - 1)];
  if (fraction >= 1.0) return samples_[i + 1];
  const TrajectoryPoint& a = samples_[i];
  const TrajectoryPoint& b = samples_[i + 1];
  TrajectoryPoint p;
  p.time_s = a.time_s + fraction * (b.time_s - a.time_s);
  p.q = models::interpolate_joints(a.q, b.q, fraction);
  p.end_effector.position =
      a.end_effector.position + fraction * (b.end_effector.position - a.end_effector.position);
  p.end_effector.orientation =
      a.end_effector.orientation.slerp(fraction, b.end_effector.orientation);
  p.arc_length_m = a.arc_length_m + fraction * (b.arc_length_m - a.arc_length_m);
  return p;
}

TrajectoryPoint ReferenceTrajectory::at_time(double t_s) const {
  TELOS_CHECK(!std::isnan(t_s), "time must not be NaN");
  const double t = std::clamp(t_s, 0.0, duration());
  const auto i = std::min(static_cast<std::size_t>(t / dt_), samples_.size() - 1);
  const double span = i + 1 < samples_.size() ? samples_[i + 1].time_s - samples_[i].time_s : 0.0;
  return interpolate(i, span > 0.0 ? (t - samples_[i].time_s) / span : 0.0);
}

TrajectoryPoint ReferenceTrajectory::at_arc_length(double s_m) const {
  TELOS_CHECK(!std::isnan(s_m), "arc length must not be NaN");
  const double s = std::clamp(s_m, 0.0, arc_length());
  // First sample whose arc length reaches s.
  const auto it = std::lower_bound(
      samples_.begin(), samples_.end(), s,
      [](const TrajectoryPoint& p, double value) { return p.arc_length_m < value; });
  if (it == samples_.begin()) return samples_.front();
  if (it == samples_.end()) return samples_.back();
  const auto i = static_cast<std::size_t>(it - samples_.begin()) - 1;
  const double span = samples_[i + 1].arc_length_m - samples_[i].arc_length_m;
  return interpolate(i, span > 0.0 ? (s - samples_[i].arc_length_m) / span : 1.0);
}

std::size_t ReferenceTrajectory::nearest(const Joints& q) const {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const double d = models::joint_difference(samples_[i].q, q).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::size_t ReferenceTrajectory::nearest(const Vec3& position) const {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const double d = (samples_[i].end_effector.position - position).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

TrajectoryPoint ReferenceTrajectory::look_ahead(std::size_t index, double distance_m) const {
  TELOS_CHECK(index < samples_.size(), "sample index out of range");
  return at_arc_length(samples_[index].arc_length_m + std::max(distance_m, 0.0));
}

TrajectoryPoint ReferenceTrajectory::look_ahead(const Joints& q, double distance_m) const {
  return look_ahead(nearest(q), distance_m);
}

TrajectoryPoint ReferenceTrajectory::look_ahead(const Vec3& position, double distance_m) const {
  return look_ahead(nearest(position), distance_m);
}

}  // namespace telos::planners
