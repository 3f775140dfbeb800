#pragma once

#include <span>
#include <string_view>

#include "telos/core/input_error.hpp"

namespace telos::models {

/// The behaviour of a simulated operator. Start from a profile (`novice`, `end_user`) and
/// override single values by key (`set`); every key reads `operator.<field>`. Units are in the
/// names; raw-signal quantities are in device full-scale units (axes and pressure span [−1, 1]).
struct OperatorParams {
  // Noise.
  double beta_true = 4.0;            ///< Boltzmann rationality of commanded directions (>= 0)
  double reaction_delay_s = 0.2;     ///< acts on the end-effector pose seen this long ago
  double tremor_sd = 0.02;           ///< stationary s.d. of tremor on raw axes / pressure
  double tremor_bandwidth_hz = 6.0;  ///< corner frequency of the tremor's first-order low pass
  double magnitude_noise_sd = 0.1;   ///< s.d. of the multiplicative noise on the deflection
  // Mode switching.
  double switch_time_joystick_s = 0.3;    ///< per button press
  double switch_time_sip_n_puff_s = 0.6;  ///< per hard puff or sip
  double press_hold_s = 0.1;              ///< how long one press / hard puff is held
  double mode_hysteresis = 0.6;           ///< share margin a mode needs to be switched to
  double rotation_length_scale_m = 0.1;   ///< m per rad: weighs rotation against translation
  // Pursuit.
  double look_ahead_m = 0.1;             ///< aim this far ahead along the reference
  double gain_per_s = 3.0;               ///< wanted speed = gain × remaining error
  double align_radius_m = 0.06;          ///< start aligning orientation this close to the goal
  double ready_position_m = 0.01;        ///< grasp when closer than this ...
  double ready_rotation_rad = 0.05;      ///< ... and rotated less than this from the goal
  double deadband_position_m = 0.003;    ///< per-axis errors below this are left alone
  double deadband_rotation_rad = 0.015;  ///< per-axis rotation errors below this are left alone
  // Correlated direction error (`operator.model: correlated`).
  double correlation_time_s = 0.5;      ///< time constant of the direction error's OU process
  double direction_error_sd_rad = 0.3;  ///< stationary s.d. of each direction-error component
  double direction_bias_rad = 0.0;      ///< constant error: rotation about the vertical axis
  // Submovements (`operator.model: submovement`).
  double submovement_count = 2.0;       ///< planned submovements per reach (an integer, 1..8)
  double primary_fraction = 0.85;       ///< share of the remaining error a non-final one covers
  double submovement_base_s = 0.3;      ///< duration T = base + per_bit · log2(1 + D / ready)
  double submovement_per_bit_s = 0.15;  ///< Fitts slope of a submovement's duration (s/bit)
  double submovement_gap_s = 0.25;      ///< reaction gap between submovements
  double aim_noise_fraction = 0.05;     ///< aimed-point error s.d. per unit distance moved
  // Hesitation (every model).
  double idle_rate_per_s = 0.0;     ///< idle bouts started per second of moving
  double idle_median_s = 0.5;       ///< median idle-bout length (log-normal)
  double idle_log_sd = 0.5;         ///< s.d. of the log of the idle-bout length
  double one_axis_at_a_time = 0.0;  ///< 1: on the joystick, push only the largest axis
  /// Letting go while the arm goes the right way (every model): no new command while the arm
  /// seen moves at >= half full speed within this angle of the wanted direction (rad, 0: never).
  double release_angle_rad = 0.0;
  /// 1: the joystick's axes saturate separately (a gamepad): the `boltzmann` and `correlated`
  /// commands push their largest axis to the deflection, so a diagonal is faster than an axis.
  double square_gate = 0.0;
  /// Probability that a moving joystick command is pushed to the stick's rim (every model):
  /// whatever the wanted speed and the magnitude noise, the drawn direction u (unit) becomes the
  /// axes clamp(g · u, −1, 1), g uniform in [1, rim_gain] per push, skipping the square gate
  /// (0: never, today's behaviour).
  double rim_push = 0.0;
  /// How far past an axis's saturation a push reaches at most, in [1, √2]: 1 puts every rim push
  /// at full speed, √2 lets a diagonal reach both axes' ends (a full square).
  double rim_gain = 1.0;

  /// Fewer errors, little tremor: a person without motor impairment on first use.
  [[nodiscard]] static OperatorParams novice();
  /// Lower β_true, more tremor, slower reactions and switching: an assistive end user.
  [[nodiscard]] static OperatorParams end_user();
  /// Fitted to recorded gamepad teleoperation in Cartesian velocity mode (docs/realism.md):
  /// the parameters of the `submovement` and `correlated` models and of hesitation.
  [[nodiscard]] static OperatorParams calibrated_gamepad();
  /// The profile called `name` ("novice", "end-user" or "calibrated-gamepad"); throws
  /// `telos::InputError` at `where`.
  [[nodiscard]] static OperatorParams profile(std::string_view name, const InputLocation& where);

  /// Sets the field named `key` (e.g. "operator.beta_true" or "beta_true"). Throws
  /// `telos::InputError` at `where` for an unknown key. The value is checked by `validate`.
  void set(std::string_view key, double value, const InputLocation& where);
  /// Throws `telos::InputError` naming `source` and the key of the first value out of range
  /// (every value finite; times, s.d.s, gains >= 0; probabilities and shares in range).
  void validate(std::string_view source) const;
  /// The part of `validate` for the correlated, submovement and hesitation parameters.
  void validate_model_params(std::string_view source) const;
  /// Every key `set` accepts, with the "operator." prefix.
  [[nodiscard]] static std::span<const std::string_view> keys();
};

}  // namespace telos::models
