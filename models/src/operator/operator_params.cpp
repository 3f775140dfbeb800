#include "telos/models/operator/operator_params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "raw_signal_check.hpp"

namespace telos::models {

namespace {

struct Field {
  std::string_view key;  // with the "operator." prefix
  double OperatorParams::*member;
};

constexpr std::array<Field, 34> kFields = {{
    {"operator.beta_true", &OperatorParams::beta_true},
    {"operator.reaction_delay_s", &OperatorParams::reaction_delay_s},
    {"operator.tremor_sd", &OperatorParams::tremor_sd},
    {"operator.tremor_bandwidth_hz", &OperatorParams::tremor_bandwidth_hz},
    {"operator.magnitude_noise_sd", &OperatorParams::magnitude_noise_sd},
    {"operator.switch_time_joystick_s", &OperatorParams::switch_time_joystick_s},
    {"operator.switch_time_sip_n_puff_s", &OperatorParams::switch_time_sip_n_puff_s},
    {"operator.press_hold_s", &OperatorParams::press_hold_s},
    {"operator.mode_hysteresis", &OperatorParams::mode_hysteresis},
    {"operator.rotation_length_scale_m", &OperatorParams::rotation_length_scale_m},
    {"operator.look_ahead_m", &OperatorParams::look_ahead_m},
    {"operator.gain_per_s", &OperatorParams::gain_per_s},
    {"operator.align_radius_m", &OperatorParams::align_radius_m},
    {"operator.ready_position_m", &OperatorParams::ready_position_m},
    {"operator.ready_rotation_rad", &OperatorParams::ready_rotation_rad},
    {"operator.deadband_position_m", &OperatorParams::deadband_position_m},
    {"operator.deadband_rotation_rad", &OperatorParams::deadband_rotation_rad},
    {"operator.correlation_time_s", &OperatorParams::correlation_time_s},
    {"operator.direction_error_sd_rad", &OperatorParams::direction_error_sd_rad},
    {"operator.direction_bias_rad", &OperatorParams::direction_bias_rad},
    {"operator.submovement_count", &OperatorParams::submovement_count},
    {"operator.primary_fraction", &OperatorParams::primary_fraction},
    {"operator.submovement_base_s", &OperatorParams::submovement_base_s},
    {"operator.submovement_per_bit_s", &OperatorParams::submovement_per_bit_s},
    {"operator.submovement_gap_s", &OperatorParams::submovement_gap_s},
    {"operator.aim_noise_fraction", &OperatorParams::aim_noise_fraction},
    {"operator.idle_rate_per_s", &OperatorParams::idle_rate_per_s},
    {"operator.idle_median_s", &OperatorParams::idle_median_s},
    {"operator.idle_log_sd", &OperatorParams::idle_log_sd},
    {"operator.one_axis_at_a_time", &OperatorParams::one_axis_at_a_time},
    {"operator.release_angle_rad", &OperatorParams::release_angle_rad},
    {"operator.square_gate", &OperatorParams::square_gate},
    {"operator.rim_push", &OperatorParams::rim_push},
    {"operator.rim_gain", &OperatorParams::rim_gain},
}};

constexpr std::array<std::string_view, kFields.size()> kKeys = [] {
  std::array<std::string_view, kFields.size()> keys{};
  for (std::size_t i = 0; i < kFields.size(); ++i) keys[i] = kFields[i].key;
  return keys;
}();

enum class Bound { kNonNegative, kPositive };

void check(double value, std::string_view key, Bound bound, std::string_view source,
           double upper = INFINITY, bool upper_open = false) {
  const bool lower_ok = bound == Bound::kPositive ? value > 0.0 : value >= 0.0;
  const bool upper_ok = upper_open ? value < upper : value <= upper;
  if (std::isfinite(value) && lower_ok && upper_ok) return;
  std::string expected = bound == Bound::kPositive ? "> 0" : ">= 0";
  if (std::isfinite(upper))
    expected += std::string(upper_open ? " and < " : " and <= ") + detail::format_double(upper);
  throw InputError(InputLocation(std::string(source)), std::string(key) +
                                                           ": expected a finite value " + expected +
                                                           ", got " + detail::format_double(value));
}

}  // namespace

OperatorParams OperatorParams::novice() { return OperatorParams{}; }

OperatorParams OperatorParams::end_user() {
  OperatorParams p;
  p.beta_true = 1.5;
  p.reaction_delay_s = 0.3;
  p.tremor_sd = 0.06;
  p.tremor_bandwidth_hz = 4.0;
  p.magnitude_noise_sd = 0.25;
  p.switch_time_joystick_s = 0.45;
  p.switch_time_sip_n_puff_s = 0.9;
  p.press_hold_s = 0.15;
  p.gain_per_s = 2.5;
  return p;
}

OperatorParams OperatorParams::calibrated_gamepad() {
  OperatorParams p;
  // Fitted to recorded gamepad reaches (docs/realism.md, Calibration); rounded.
  p.reaction_delay_s = 0.25;
  p.tremor_sd = 0.0;
  p.look_ahead_m = 1.0;
  // correlated
  p.correlation_time_s = 0.808;
  p.direction_error_sd_rad = 0.767;
  p.magnitude_noise_sd = 0.138;
  p.gain_per_s = 2.33;
  // submovement (fitted with the hesitation, letting-go and rim values below held)
  p.submovement_count = 2.0;
  p.primary_fraction = 0.3;
  p.submovement_base_s = 0.394;
  p.submovement_per_bit_s = 0.0;
  p.submovement_gap_s = 0.558;
  p.aim_noise_fraction = 0.499;
  // hesitation, letting go and rim pushes (fitted once, with correlated)
  p.idle_rate_per_s = 0.0346;
  p.idle_median_s = 4.0;
  p.idle_log_sd = 0.8;
  p.release_angle_rad = 0.171;
  p.rim_push = 0.737;
  p.rim_gain = 1.08;
  // The recorded gamepad's axes saturate separately (0.05 m/s each, 0.071 m/s on a diagonal).
  p.square_gate = 1.0;
  return p;
}

OperatorParams OperatorParams::profile(std::string_view name, const InputLocation& where) {
  if (name == "novice") return novice();
  if (name == "end-user") return end_user();
  if (name == "calibrated-gamepad") return calibrated_gamepad();
  throw InputError(where,
                   "operator.profile: expected \"novice\", \"end-user\" or \"calibrated-gamepad\", "
                   "got \"" +
                       std::string(name) + "\"");
}

void OperatorParams::set(std::string_view key, double value, const InputLocation& where) {
  for (const Field& f : kFields) {
    if (f.key == key || f.key.substr(9) == key) {
      this->*f.member = value;
      return;
    }
  }
  std::string known;
  for (const Field& f : kFields)
    known += (known.empty() ? "" : ", ") + std::string(f.key.substr(9));
  throw InputError(
      where, "unknown operator parameter \"" + std::string(key) + "\": expected one of " + known);
}

std::span<const std::string_view> OperatorParams::keys() { return kKeys; }

void OperatorParams::validate(std::string_view source) const {
  using B = Bound;
  check(beta_true, "operator.beta_true", B::kNonNegative, source, 1e3);
  check(reaction_delay_s, "operator.reaction_delay_s", B::kNonNegative, source);
  check(tremor_sd, "operator.tremor_sd", B::kNonNegative, source, 1.0);
  check(tremor_bandwidth_hz, "operator.tremor_bandwidth_hz", B::kPositive, source);
  check(magnitude_noise_sd, "operator.magnitude_noise_sd", B::kNonNegative, source, 1.0);
  check(switch_time_joystick_s, "operator.switch_time_joystick_s", B::kPositive, source);
  check(switch_time_sip_n_puff_s, "operator.switch_time_sip_n_puff_s", B::kPositive, source);
  check(press_hold_s, "operator.press_hold_s", B::kPositive, source,
        std::min(switch_time_joystick_s, switch_time_sip_n_puff_s), true);
  check(mode_hysteresis, "operator.mode_hysteresis", B::kNonNegative, source, 1.0, true);
  check(rotation_length_scale_m, "operator.rotation_length_scale_m", B::kPositive, source);
  check(look_ahead_m, "operator.look_ahead_m", B::kPositive, source);
  check(gain_per_s, "operator.gain_per_s", B::kPositive, source);
  check(align_radius_m, "operator.align_radius_m", B::kPositive, source);
  check(ready_position_m, "operator.ready_position_m", B::kPositive, source);
  check(ready_rotation_rad, "operator.ready_rotation_rad", B::kPositive, source);
  check(deadband_position_m, "operator.deadband_position_m", B::kNonNegative, source);
  check(deadband_rotation_rad, "operator.deadband_rotation_rad", B::kNonNegative, source);
  validate_model_params(source);
}

void OperatorParams::validate_model_params(std::string_view source) const {
  using B = Bound;
  check(correlation_time_s, "operator.correlation_time_s", B::kPositive, source);
  check(direction_error_sd_rad, "operator.direction_error_sd_rad", B::kNonNegative, source, 3.0);
  check(std::abs(direction_bias_rad), "operator.direction_bias_rad", B::kNonNegative, source,
        std::numbers::pi);
  check(submovement_count, "operator.submovement_count", B::kPositive, source, 8.0);
  if (submovement_count != std::floor(submovement_count) || submovement_count < 1.0) {
    throw InputError(InputLocation(std::string(source)),
                     "operator.submovement_count: expected an integer from 1 to 8, got " +
                         detail::format_double(submovement_count));
  }
  check(primary_fraction, "operator.primary_fraction", B::kPositive, source, 1.0);
  check(submovement_base_s, "operator.submovement_base_s", B::kPositive, source);
  check(submovement_per_bit_s, "operator.submovement_per_bit_s", B::kNonNegative, source);
  check(submovement_gap_s, "operator.submovement_gap_s", B::kNonNegative, source);
  check(aim_noise_fraction, "operator.aim_noise_fraction", B::kNonNegative, source, 1.0);
  check(idle_rate_per_s, "operator.idle_rate_per_s", B::kNonNegative, source, 100.0);
  check(idle_median_s, "operator.idle_median_s", B::kPositive, source);
  check(idle_log_sd, "operator.idle_log_sd", B::kNonNegative, source, 3.0);
  check(release_angle_rad, "operator.release_angle_rad", B::kNonNegative, source, std::numbers::pi);
  check(rim_push, "operator.rim_push", B::kNonNegative, source, 1.0);
  if (!(rim_gain >= 1.0 && rim_gain <= std::numbers::sqrt2)) {
    throw InputError(InputLocation(std::string(source)),
                     "operator.rim_gain: expected a value in [1, 1.4142], got " +
                         detail::format_double(rim_gain));
  }
  if (square_gate != 0.0 && square_gate != 1.0) {
    throw InputError(
        InputLocation(std::string(source)),
        "operator.square_gate: expected 0 or 1, got " + detail::format_double(square_gate));
  }
  if (one_axis_at_a_time != 0.0 && one_axis_at_a_time != 1.0) {
    throw InputError(InputLocation(std::string(source)),
                     "operator.one_axis_at_a_time: expected 0 or 1, got " +
                         detail::format_double(one_axis_at_a_time));
  }
}

}  // namespace telos::models
