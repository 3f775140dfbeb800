#include "telos/models/inference/annealing.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

double reflect_into(double x, double lo, double hi) {
  if (hi <= lo) return lo;
  // Reflect at the bounds until inside (a proposal is at most a few ranges away).
  for (int i = 0; i < 64 && (x < lo || x > hi); ++i) x = x < lo ? 2.0 * lo - x : 2.0 * hi - x;
  return std::clamp(x, lo, hi);
}

SearchResult anneal(const SearchObjective& objective, std::span<const SearchDimension> dims,
                    const AnnealingSchedule& s, RandomStream& rng) {
  TELOS_CHECK(!dims.empty(), "at least one dimension");
  TELOS_CHECK(s.iterations >= 1, "at least one proposal");
  TELOS_CHECK(s.initial_temperature > 0.0 && s.final_temperature > 0.0, "positive temperatures");
  for (const auto& d : dims) {
    TELOS_CHECK(d.lo <= d.start && d.start <= d.hi, "start in range");
    TELOS_CHECK(d.initial_step > 0.0 && d.final_step > 0.0, "positive proposal steps");
  }
  std::vector<double> x(dims.size());
  for (std::size_t i = 0; i < dims.size(); ++i) x[i] = dims[i].start;
  double fx = objective(x);
  SearchResult best{x, fx, 1};
  std::vector<double> y(dims.size());
  for (int k = 0; k < s.iterations; ++k) {
    const double frac = s.iterations == 1 ? 1.0 : static_cast<double>(k) / (s.iterations - 1);
    const double temperature =
        s.initial_temperature * std::pow(s.final_temperature / s.initial_temperature, frac);
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const auto& d = dims[i];
      const double step = d.initial_step * std::pow(d.final_step / d.initial_step, frac);
      y[i] = reflect_into(x[i] + step * rng.normal(), d.lo, d.hi);
    }
    const double fy = objective(y);
    ++best.evaluations;
    const double u = rng.uniform();  // drawn every time so the stream's use is fixed
    if (fy <= fx || u < std::exp(-(fy - fx) / temperature)) {
      x = y;
      fx = fy;
    }
    if (fy < best.value) {
      best.x = y;
      best.value = fy;
    }
  }
  return best;
}

}  // namespace telos::models
