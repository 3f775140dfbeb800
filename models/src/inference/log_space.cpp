#include "telos/models/inference/log_space.hpp"

#include <cmath>
#include <limits>

namespace telos::models {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
}  // namespace

double log_add_exp(double a, double b) {
  const double hi = a > b ? a : b;
  const double lo = a > b ? b : a;
  if (hi == kNegInf) return kNegInf;
  return hi + std::log1p(std::exp(lo - hi));
}

double max_value(std::span<const double> values) {
  double m = kNegInf;
  for (const double v : values) m = v > m ? v : m;
  return m;
}

double log_sum_exp(std::span<const double> values) {
  const double m = max_value(values);
  if (m == kNegInf) return kNegInf;
  double s = 0.0;
  for (const double v : values) s += std::exp(v - m);
  return m + std::log(s);
}

}  // namespace telos::models
