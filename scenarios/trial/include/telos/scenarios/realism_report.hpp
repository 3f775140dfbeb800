#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "telos/scenarios/realism_statistics.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// What `telos realism` compares (docs/realism.md): recorded command logs against simulated
/// trials of a scenario with the same layout.
struct RealismRequest {
  std::filesystem::path goals_file;         ///< the logs' goal file (`telos infer` format)
  std::vector<std::filesystem::path> logs;  ///< labelled logs, one reach each
  std::filesystem::path scenario;           ///< the simulated layout
  std::vector<Override> overrides;          ///< `--set` values for the scenario
  std::size_t trials = 50;  ///< simulated reaches, seeds seed … seed + trials − 1
  std::uint64_t seed = 1;
  /// Simulated rows are taken at the first tick at or after each multiple of this (s): the
  /// recordings' mean row spacing.
  double sample_period_s = 0.055;
};

/// The distances of one statistic: recorded (all participants) against simulated, and each
/// participant against the other participants (leave one participant out).
struct RealismDistance {
  RealismStatistic statistic = RealismStatistic::kSpeed;
  double ks = 0.0;  ///< Kolmogorov–Smirnov, recorded vs simulated
  double w1 = 0.0;  ///< Wasserstein-1, recorded vs simulated (the statistic's unit)
  double lopo_ks_mean = 0.0;
  double lopo_ks_max = 0.0;
  double lopo_w1_mean = 0.0;
  double lopo_w1_max = 0.0;
  std::size_t recorded_n = 0;
  std::size_t simulated_n = 0;
};

/// Everything a realism run measured.
struct RealismReport {
  RealismSamples recorded;
  RealismSamples simulated;
  std::vector<std::pair<std::string, RealismSamples>> participants;  ///< by name, sorted
  std::vector<RealismDistance> distances;                            ///< one per statistic
  std::size_t simulated_reached = 0;  ///< simulated trials that reached their goal
};

/// A log's participant: its folder's name without a trailing `_r<digits>` round suffix.
[[nodiscard]] std::string participant_of(const std::filesystem::path& log);

/// Reads the logs and the goal file, simulates the trials and measures every statistic.
/// Throws `telos::InputError` (file:line, key) for a bad goal file, log or scenario, a log
/// without a goal column, fewer than two participants, or no trials.
[[nodiscard]] RealismReport run_realism(const RealismRequest& request);

/// `statistic,ks,w1,lopo_ks_mean,lopo_ks_max,lopo_w1_mean,lopo_w1_max,recorded_n,simulated_n`.
[[nodiscard]] std::string realism_distances_csv(const RealismReport& report);
/// `source,participant,reaches,arrived,share`: how many reaches arrived at their goal — a
/// recorded one when a row came within `kArrivalRadius` of it (all participants, then each), a
/// simulated one when its trial reached the goal within the time limit.
[[nodiscard]] std::string realism_arrivals_csv(const RealismReport& report);
/// `source,participant,statistic,value`: every sample (source recorded or simulated).
[[nodiscard]] std::string realism_samples_csv(const RealismReport& report);
/// `source,bin_low,bin_high,mean_angle,n`: the goal angle along the path.
[[nodiscard]] std::string realism_progress_csv(const RealismReport& report);

}  // namespace telos::scenarios
