#pragma once

#include <functional>
#include <span>
#include <vector>

#include "telos/core/random_stream.hpp"

namespace telos::models {

/// One coordinate of a box-bounded search: its range, start point and proposal step sizes.
struct SearchDimension {
  double lo = 0.0;
  double hi = 1.0;
  double start = 0.0;
  double initial_step = 0.1;  ///< proposal standard deviation at the start (units of the value)
  double final_step = 1e-3;   ///< … and at the end
};

/// How the temperature and the number of proposals of an annealing run go.
struct AnnealingSchedule {
  int iterations = 160;               ///< proposals after the start point
  double initial_temperature = 0.05;  ///< in units of the objective (nats of log-loss)
  double final_temperature = 1e-5;
};

/// The best point an annealing run saw.
struct SearchResult {
  std::vector<double> x;
  double value = 0.0;
  int evaluations = 0;
};

/// The objective of a search: a value for a point (one coordinate per dimension).
using SearchObjective = std::function<double(std::span<const double>)>;

/// Simulated annealing in a box (docs/model.md, `telos fit`): each proposal moves each axis by a
/// Gaussian step (reflected into its range), the step sizes and temperature shrink geometrically
/// from their initial to their final values, a worse proposal is accepted with probability
/// exp(−increase / temperature), and the best point seen is returned. Draws only from `rng`, in
/// a fixed order (one normal per coordinate, then one uniform, per proposal): the same
/// objective, dimensions, schedule and stream give the same result.
/// @pre dims non-empty, lo <= start <= hi, positive steps and temperatures, iterations >= 1.
[[nodiscard]] SearchResult anneal(const SearchObjective& objective,
                                  std::span<const SearchDimension> dims,
                                  const AnnealingSchedule& schedule, RandomStream& rng);

/// `x` reflected at the bounds of [lo, hi] until it lies inside.
[[nodiscard]] double reflect_into(double x, double lo, double hi);

}  // namespace telos::models
