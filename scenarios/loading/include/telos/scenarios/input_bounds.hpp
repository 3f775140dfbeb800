#pragma once
// Upper bounds on every value that sizes memory or work, checked where the value is read (the
// scenario, goal-file, study and sweep loaders, so `telos validate` rejects what `telos run`
// could not do), and the counts memory is reserved from. docs/scenario.md lists them.

#include <cstddef>
#include <cstdint>

namespace telos::scenarios {

/// Ticks per trial, `ceil(trial.time_limit_s / trial.dt)`: 1e6 (2.8 h at 100 Hz).
inline constexpr double kMaxTicksPerTrial = 1e6;
/// `inference.rate_hz`: at most 1000 Hz, and at most one step per tick (`1 / trial.dt`).
inline constexpr double kMaxInferenceRateHz = 1000.0;
/// Samples in the action source's moving-average window, `inference.window_s · rate_hz`: 1e4.
inline constexpr double kMaxWindowSamples = 1e4;
/// Goals in a scenario or goal file: 64.
inline constexpr std::size_t kMaxGoals = 64;
/// Objects in a scenario's `world.objects`: 256.
inline constexpr std::size_t kMaxObjects = 256;
/// An object's extent (box size, cylinder radius and height) and every coordinate of an object's
/// position: at most 10 m, ten times the arm's reach (so the collision check stays exact).
inline constexpr double kMaxWorldExtentM = 10.0;
/// `planner.max_iterations`: 1e7 (RRTConnect needs well under 1e5 in the paper's scenes).
inline constexpr std::int64_t kMaxPlannerIterations = 10'000'000;
/// Trials in one sweep (cells × trials per cell): 1e7.
inline constexpr std::uint64_t kMaxTrialsPerSweep = 10'000'000;
/// Cells in one sweep's grid: 1e5.
inline constexpr std::uint64_t kMaxGridCells = 100'000;

}  // namespace telos::scenarios
