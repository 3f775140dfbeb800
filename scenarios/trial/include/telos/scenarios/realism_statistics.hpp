#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"

namespace telos::scenarios {

/// One reach as the realism statistics see it (docs/realism.md): sampled times, end-effector
/// positions and the person's own linear command, toward one true goal.
struct RealismTrajectory {
  std::string participant;     ///< who drove (recorded) or "simulated"
  std::vector<double> t;       ///< s, increasing
  std::vector<Vec3> position;  ///< m
  std::vector<Vec3> command;   ///< m/s, before any assistance
  Vec3 goal = Vec3::Zero();    ///< the true goal's position (m)
};

/// The statistics that characterise how people drive (docs/realism.md).
enum class RealismStatistic : std::uint8_t {
  kSpeed,                 ///< command speed of moving rows (m/s)
  kGoalAngle,             ///< angle between a moving command and the line to the goal (rad)
  kIdleFraction,          ///< share of a reach's rows with no command
  kIdleBout,              ///< length of each idle bout before the last command (s)
  kErrorCorrelationTime,  ///< first lag where the goal angle's autocorrelation falls below 1/e (s)
  kPathRatio,             ///< path length over the straight distance to the goal
  kTimePerDistance,       ///< reach duration over the straight distance to the goal (s/m)
  kVelocityPeaks,         ///< velocity peaks (submovements) per reach
};
inline constexpr std::size_t kRealismStatisticCount = 8;

/// "speed", "goal_angle", "idle_fraction", "idle_bout", "error_correlation_time",
/// "path_ratio", "time_per_distance", "velocity_peaks".
[[nodiscard]] std::string_view realism_statistic_name(RealismStatistic statistic);

/// The progress bins of the goal angle along the path (fraction of the start's distance to the
/// goal covered: [0, 0.1), …, [0.9, 1]).
inline constexpr std::size_t kProgressBins = 10;

/// Samples of every statistic over a set of reaches, and the goal angle per progress bin.
struct RealismSamples {
  std::array<std::vector<double>, kRealismStatisticCount> values;
  std::array<double, kProgressBins> angle_sum{};
  std::array<std::size_t, kProgressBins> angle_count{};
  std::size_t reaches = 0;  ///< reaches offered to `add_realism_samples`
  std::size_t arrived = 0;  ///< of them, those with a row within `kArrivalRadius` of the goal

  [[nodiscard]] const std::vector<double>& of(RealismStatistic s) const {
    return values[static_cast<std::size_t>(s)];
  }
};

/// A command slower than this is idle (m/s).
inline constexpr double kIdleSpeed = 1e-3;

/// A reach ends at its first row this close to its goal (m): the recorded reaches stop there,
/// so a simulated one (which goes on to grasp) is cut the same way.
inline constexpr double kReachEndRadius = 0.02;

/// A reach has arrived when one of its rows is this close to its goal (m). Every recording stops
/// once its round's goal is reached, its last row 0.018–0.0225 m from the goal, so each recorded
/// reach arrives by this measure (a simulated trial is judged by its own end instead: whether it
/// reached the goal within its time limit).
inline constexpr double kArrivalRadius = 0.025;

/// Adds the statistics of `trajectory` to `samples` (docs/realism.md gives each definition),
/// over its rows up to the first one within `kReachEndRadius` of the goal. Every reach counts in
/// `reaches`, and in `arrived` when a row is within `kArrivalRadius`; reaches with fewer than three
/// rows up to it or no moving row add no statistic.
void add_realism_samples(const RealismTrajectory& trajectory, RealismSamples* samples);

/// Wasserstein-1 distance between two empirical distributions: ∫ |F_a − F_b| dx.
/// 0 when both are empty, infinite when only one is (a statistic one side never shows).
[[nodiscard]] double wasserstein1(std::vector<double> a, std::vector<double> b);
/// Kolmogorov–Smirnov distance sup |F_a − F_b|; 0 when both are empty, 1 when only one is.
[[nodiscard]] double ks_distance(std::vector<double> a, std::vector<double> b);

}  // namespace telos::scenarios
