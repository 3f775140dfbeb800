#pragma once
/// @file Bringing a real arm to a scenario's start before a hardware-in-the-loop trial: a
/// collision-free joint path planned with OMPL (as the operator's references are), followed
/// slowly, with the measured joints closing the loop.

#include <cstdint>
#include <memory>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/planners/reference_trajectory.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

/// How the arm is brought to `robot.start`. Defaults are documented in docs/hardware.md.
struct MoveToStartOptions {
  /// Fraction of each joint's speed limit the move may use: 0.2 is 7.2°/s on j1–j3 and 9.6°/s
  /// on j4–j6. Every command of the move is within it.
  double speed_fraction = 0.2;
  /// End-effector speed cap along the planned path, m/s.
  double max_linear_speed = 0.05;
  /// The arm is at the start when no joint is farther than this from it, rad (~2.9°). Farther,
  /// the move is needed (and `--no-move-to-start` refuses to run).
  double start_tolerance_rad = 0.05;
  /// The move has arrived once the path is over and no joint is farther than this, rad.
  double arrival_tolerance_rad = 0.01;
  /// Feedback on the measured joints: rad/s of command per rad behind the path.
  double gain_per_s = 2.0;
  /// Time allowed after the path's own duration for the arm to arrive, s.
  double settle_s = 5.0;
};

/// The largest joint distance from `q` to the scenario's start (the short way round for the
/// continuous joints), rad.
[[nodiscard]] double distance_to_start(const Scenario& scenario, const Joints& q);

/// A planned move to the scenario's start and the law that follows it. Immutable once planned.
class MoveToStart {
 public:
  /// Plans from `measured` to `scenario.start` (the scenario's collision world, planner and
  /// seed). Throws `telos::InputError` naming `robot.start` when the measured arm is out of its
  /// limits or in collision, or when no collision-free path is found.
  static MoveToStart plan(const Scenario& scenario, const models::ArmState& measured,
                          const MoveToStartOptions& options = {});

  /// The joint velocities (rad/s) for move tick `tick` (from 0) with the arm measured at `q`:
  /// the path's own velocity plus `gain_per_s` times the lag behind it, scaled down uniformly to
  /// within `speed_fraction` of the limits. Allocates nothing.
  [[nodiscard]] Joints command(std::int64_t tick, const Joints& q) const;
  /// Whether the path is over and the arm within `arrival_tolerance_rad` of the start.
  [[nodiscard]] bool arrived(std::int64_t tick, const Joints& q) const;
  /// Whether the move took longer than its path plus `settle_s` without arriving.
  [[nodiscard]] bool timed_out(std::int64_t tick) const;
  /// The planned path's duration, s.
  [[nodiscard]] double duration_s() const { return path_->duration(); }
  [[nodiscard]] const planners::ReferenceTrajectory& path() const { return *path_; }

 private:
  MoveToStart(std::shared_ptr<const planners::ReferenceTrajectory> path, Joints start,
              MoveToStartOptions options);

  std::shared_ptr<const planners::ReferenceTrajectory> path_;
  Joints start_;
  MoveToStartOptions options_;
  models::JointLimits limits_;
};

}  // namespace telos::scenarios
