#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "telos/core/clock.hpp"
#include "telos/models/operator/correlated_direction.hpp"
#include "telos/models/operator/hesitation.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/operator/operator_model.hpp"
#include "telos/models/operator/operator_params.hpp"
#include "telos/models/operator/submovement_generator.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// How a simulated operator's intents are chosen: a fixed script or a random draw per trial.
using IntentSpec = std::variant<std::vector<ScriptedIntent>, IntentDrawOptions>;

/// Everything a simulated operator is built from.
struct SimulatedOperatorConfig {
  OperatorParams params;    ///< behaviour (a profile with overrides)
  std::vector<Goal> goals;  ///< the scenario's goals, indexed as in the intent schedule
  IntentSpec intent = IntentDrawOptions{};
  double dt_s = Clock::kDefaultDt;  ///< the kernel's tick length
  std::string source = "operator";  ///< where the config came from, for error messages
  /// How commands are made in the active mode (`operator.model`): `boltzmann`, `submovement` or
  /// `correlated` (a `log` is a `CommandLogOperator`, not a simulated operator).
  OperatorModel model = OperatorModel::kBoltzmann;
};

/// A stochastic human at the interface (docs/operator.md, "The simulated operator").
///
/// Each tick it (1) takes the intended goal from its schedule and replans from the current
/// configuration when it changed; (2) looks at the end-effector pose it saw `reaction_delay_s`
/// ago; (3) wants the twist toward the reference's look-ahead point and, within
/// `align_radius_m` of the goal, toward the goal pose including its orientation; once within
/// `ready_*` of the goal it goes to finger mode and closes the gripper; (4) picks the mode whose
/// subspace carries the largest share of that twist (rotation weighted by
/// `rotation_length_scale_m`), switching only when another mode's share beats the active one by
/// `mode_hysteresis` or the active one has nothing left to do, each switch action costing the
/// interface's switch time; (5) in the active mode, issues a direction drawn by
/// `sample_boltzmann_direction` around the wanted one with β = `beta_true`, at a deflection
/// `gain_per_s` × error / full speed (capped at 1) with multiplicative magnitude noise — on an
/// on/off interface as pulses whose duty is that deflection; (6) adds band-limited tremor to the
/// raw axes (always: the hand rests on the stick) or to the pressure (while blowing).
/// Step (5) is the `boltzmann` model; `correlated` draws the direction from a persistent error
/// process instead (`CorrelatedDirection`), `submovement` replaces it by minimum-jerk
/// submovements (`SubmovementGenerator`); every model may hesitate (`Hesitation`).
class SimulatedOperator final : public Operator {
 public:
  /// Throws `telos::InputError` (naming `config.source` and the key) when the params, goals,
  /// intent script/options or `dt_s` are invalid, or the reaction delay exceeds the delay line.
  explicit SimulatedOperator(SimulatedOperatorConfig config);

  [[nodiscard]] OperatorState initial_state(RandomStream& rng) const override;
  [[nodiscard]] OperatorOutput step(const OperatorInput& input, const ControlInterface& interface,
                                    const InterfaceState& display,
                                    const ReferenceProvider& references, OperatorState* state,
                                    RandomStream& rng) const override;

  [[nodiscard]] const OperatorParams& params() const { return config_.params; }
  [[nodiscard]] std::span<const Goal> goals() const { return config_.goals; }
  [[nodiscard]] const Clock& clock() const { return clock_; }
  [[nodiscard]] OperatorModel model() const { return config_.model; }

 private:
  // The raw signal of a moving tick in `active`, toward `want` ([m; rad] error).
  DeviceSignal move(const ControlInterface& interface, ControlMode active, const Twist& want,
                    OperatorState* state, RandomStream& rng) const;
  // True when the operator lets go (`release_angle_rad`): over the last 0.2 s it saw, the arm
  // moved at >= half full linear speed within that angle of `want`'s translation.
  [[nodiscard]] bool lets_go(const ControlInterface& interface, const Twist& want,
                             const OperatorState& state) const;
  // `state->reference`'s look-ahead from `seen` at `state->progress_m`, through the state's memo.
  ReferenceTarget look_ahead(const Vec3& seen, OperatorState* state) const;
  // The boltzmann and correlated models' command, as fractions of full speed.
  DeviceSignal drawn_command(const ControlInterface& interface, ControlMode active,
                             const Twist& want, OperatorState* state, RandomStream& rng) const;

  SimulatedOperatorConfig config_;
  Clock clock_;
  CorrelatedDirection correlated_;
  SubmovementGenerator submovement_;
  Hesitation hesitation_;
  std::size_t delay_ticks_ = 0;
  std::size_t release_window_ticks_ = 0;  // how far back the arm's own motion is judged
  double tremor_decay_ = 0.0;             // AR(1) coefficient per tick
  double tremor_drive_ = 0.0;             // s.d. of the innovation per tick
};

}  // namespace telos::models
