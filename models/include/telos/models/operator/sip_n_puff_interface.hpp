#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "telos/models/operator/control_interface.hpp"

namespace telos::models {

/// How strong a Sip-N-Puff reading is (docs/operator.md, "Sip-N-Puff"), by |pressure|.
enum class PressureLevel : std::uint8_t { kNothing, kSoft, kDeadBand, kHard };

/// Options of the Sip-N-Puff: the pressure thresholds (on |p|, full scale 1) and the speeds.
/// Defaults (docs/operator.md): |p| < 0.002 nothing; [0.002, 0.3) soft; [0.3, 0.5) dead band;
/// [0.5, 1] hard.
struct SipNPuffOptions {
  InterfaceSpeeds speeds;
  double soft_threshold = 0.002;     ///< `interface.soft_threshold`
  double dead_band_threshold = 0.3;  ///< `interface.dead_band_threshold`
  double hard_threshold = 0.5;       ///< `interface.hard_threshold`

  /// Throws `telos::InputError` naming `source` and the key unless the speeds are valid and
  /// 0 < soft < dead band < hard < 1.
  void validate(std::string_view source) const;
  /// The level of a reading `pressure` (sign ignored). @pre finite.
  [[nodiscard]] PressureLevel classify(double pressure) const;
};

/// The Sip-N-Puff: one pressure signal, seven 1-D modes in the order forward-back, left-right,
/// up-down, lateral-orientation (wx), vertical-orientation (wy), wrist-orientation (wz), finger.
///
/// A soft puff / sip moves the active axis at + / − full speed (`max_linear` for translations,
/// `max_angular` for rotations, `max_gripper` in finger mode where a puff closes). A hard puff /
/// sip switches to the next / previous mode (wrapping around) and locks the input: nothing is
/// read until the pressure returns to the *nothing* level. Dead-band readings do nothing.
class SipNPuffInterface final : public ControlInterface {
 public:
  /// Throws `telos::InputError` when `options` are invalid (see `SipNPuffOptions::validate`).
  explicit SipNPuffInterface(SipNPuffOptions options = {});

  [[nodiscard]] InterfaceKind kind() const override { return InterfaceKind::kSipNPuff; }
  [[nodiscard]] std::span<const ControlMode> modes() const override { return kModes; }
  [[nodiscard]] const InterfaceSpeeds& speeds() const override { return options_.speeds; }
  [[nodiscard]] bool proportional() const override { return false; }
  [[nodiscard]] const SipNPuffOptions& options() const { return options_; }

  [[nodiscard]] InterfaceOutput step(const DeviceSignal& signal, std::int64_t tick,
                                     InterfaceState* state) const override;
  /// A soft puff (command > 0) or sip (< 0) at the middle of the soft band; 0 gives nothing.
  [[nodiscard]] DeviceSignal move_signal(ControlMode mode, const SmallVec& command) const override;
  /// A hard puff (+1, next mode) or hard sip (−1, previous mode) at the middle of the hard band.
  [[nodiscard]] DeviceSignal switch_signal(int direction) const override;
  [[nodiscard]] ModeSwitchPlan switch_plan(ControlMode from, ControlMode to) const override;

  /// The nominal soft and hard pressure levels an operator aims for (band middles).
  [[nodiscard]] double soft_level() const;
  [[nodiscard]] double hard_level() const;

 private:
  static constexpr std::array<ControlMode, 7> kModes = {ControlMode::kForwardBack,
                                                        ControlMode::kLeftRight,
                                                        ControlMode::kUpDown,
                                                        ControlMode::kLateralOrientation,
                                                        ControlMode::kVerticalOrientation,
                                                        ControlMode::kWristOrientation,
                                                        ControlMode::kFinger};
  SipNPuffOptions options_;
};

}  // namespace telos::models
