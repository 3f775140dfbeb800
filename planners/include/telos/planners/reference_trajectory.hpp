#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/robot/mico_kinematics.hpp"

namespace telos::planners {

/// One point of a reference trajectory.
struct TrajectoryPoint {
  double time_s = 0.0;        ///< time from the trajectory's start (s)
  Joints q = Joints::Zero();  ///< configuration (rad; continuous joints in [0, 2π))
  Pose end_effector;          ///< end-effector pose in the base frame
  double arc_length_m = 0.0;  ///< end-effector path length from the start (m)
};

/// How a joint-space path is timed.
struct TimingOptions {
  double dt_s = 0.01;              ///< sample spacing: the kernel tick (s)
  double velocity_scale = 0.5;     ///< fraction of each joint's speed limit used, in (0, 1]
  double max_linear_speed = 0.15;  ///< end-effector speed cap along the path (m/s)
  models::JointLimits limits;      ///< the joint speed limits scaled by `velocity_scale`
};

/// A timed, collision-checked reference for the arm, sampled at kernel ticks: the configuration,
/// end-effector pose and arc length at `t = k dt`. Each segment between waypoints is a straight
/// joint-space line (continuous joints the short way) at constant speed within the joint
/// velocity limits. An immutable value: share it as `std::shared_ptr<const ReferenceTrajectory>`.
/// Every query is allocation-free.
class ReferenceTrajectory {
 public:
  /// Times `waypoints` (at least one, finite) with `timing` and samples it at every tick.
  /// `approach_start` is the index of the waypoint where the straight Cartesian approach to the
  /// goal begins (`waypoints.size() - 1` when there is none).
  /// @pre valid waypoints and positive timing options (aborts otherwise: planner output).
  ReferenceTrajectory(std::vector<Joints> waypoints, const TimingOptions& timing,
                      std::size_t approach_start);

  /// The trajectory whose `waypoints()`, `waypoint_times()`, `approach_start()`, `dt()` and
  /// `samples()` were these, as the constructor above computed them (a plan read back from the
  /// on-disk plan cache): nothing is timed or sampled again, so it is the same trajectory bit for
  /// bit without the forward kinematics of every sample.
  /// @pre one time per waypoint, the first 0 and none decreasing; one sample per tick, sample k
  /// at time min(k dt, duration()); `approach_start` a waypoint index (aborts otherwise); every
  /// value finite (not checked here: the caller checks what it read).
  [[nodiscard]] static ReferenceTrajectory restore(std::vector<Joints> waypoints,
                                                   std::vector<double> waypoint_times,
                                                   std::size_t approach_start, double dt_s,
                                                   std::vector<TrajectoryPoint> samples);

  /// The waypoints the trajectory passes through, first to last.
  [[nodiscard]] const std::vector<Joints>& waypoints() const { return waypoints_; }
  /// The time (s) at which each waypoint is reached.
  [[nodiscard]] const std::vector<double>& waypoint_times() const { return waypoint_times_; }
  /// The index of the waypoint where the straight approach begins.
  [[nodiscard]] std::size_t approach_start() const { return approach_start_; }
  /// The time (s) at which the straight approach begins.
  [[nodiscard]] double approach_start_time() const { return waypoint_times_[approach_start_]; }

  [[nodiscard]] double dt() const { return dt_; }
  /// Total duration (s): the time of the last waypoint.
  [[nodiscard]] double duration() const { return waypoint_times_.back(); }
  /// Total end-effector path length (m).
  [[nodiscard]] double arc_length() const { return samples_.back().arc_length_m; }
  /// The samples at ticks 0, 1, ..., the last one at `duration()` (its time is clamped).
  [[nodiscard]] std::span<const TrajectoryPoint> samples() const { return samples_; }
  /// The sample at tick `tick` from the trajectory's start, clamped to the ends.
  [[nodiscard]] const TrajectoryPoint& at_tick(std::int64_t tick) const;
  /// The point at time `t_s`, interpolated between samples, clamped to [0, duration()].
  [[nodiscard]] TrajectoryPoint at_time(double t_s) const;
  /// The point at arc length `s_m`, interpolated between samples, clamped to [0, arc_length()].
  [[nodiscard]] TrajectoryPoint at_arc_length(double s_m) const;

  /// The index of the sample nearest to configuration `q` (joint-space distance, continuous
  /// joints the short way). Ties go to the earliest sample.
  [[nodiscard]] std::size_t nearest(const Joints& q) const;
  /// The index of the sample whose end effector is nearest to `position` (m).
  [[nodiscard]] std::size_t nearest(const Vec3& position) const;
  /// The point `distance_m` of arc length ahead of sample `index` (clamped to the end).
  [[nodiscard]] TrajectoryPoint look_ahead(std::size_t index, double distance_m) const;
  /// The point `distance_m` ahead of the sample nearest to configuration `q`.
  [[nodiscard]] TrajectoryPoint look_ahead(const Joints& q, double distance_m) const;
  /// The point `distance_m` ahead of the sample nearest to end-effector position `position`.
  [[nodiscard]] TrajectoryPoint look_ahead(const Vec3& position, double distance_m) const;

 private:
  ReferenceTrajectory() = default;
  TrajectoryPoint interpolate(std::size_t i, double fraction) const;

  std::vector<Joints> waypoints_;
  std::vector<double> waypoint_times_;
  std::size_t approach_start_ = 0;
  double dt_ = 0.01;
  std::vector<TrajectoryPoint> samples_;
};

}  // namespace telos::planners
