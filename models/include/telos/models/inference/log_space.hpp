#pragma once
/// @file Arithmetic on log-probabilities that never produces NaN from `-inf` inputs.

#include <span>

namespace telos::models {

/// log(e^a + e^b), exact when either is `-inf`; `-inf` when both are. @pre neither is NaN/+inf.
[[nodiscard]] double log_add_exp(double a, double b);

/// log Σ e^x over `values`, computed around the maximum; `-inf` for an empty span or when every
/// entry is `-inf`. @pre no entry is NaN or `+inf`.
[[nodiscard]] double log_sum_exp(std::span<const double> values);

/// The largest entry, or `-inf` for an empty span.
[[nodiscard]] double max_value(std::span<const double> values);

}  // namespace telos::models
