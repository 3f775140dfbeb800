// consumer SCENARIO: one trial of SCENARIO (seed 7, a 2 s time limit) and five inference steps of
// the estimator bank between two goals, printed as "key value" lines.
#include <cstdio>
#include <exception>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/scenarios/trial_runner.hpp"

namespace models = telos::models;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO\n");
    return 2;
  }
  try {
    const auto runner = telos::scenarios::make_trial_runner(
        argv[1], {telos::scenarios::Override{"trial.time_limit_s", "2"}});
    const auto outcome = runner->run({}, 7);
    std::printf("status %s\nmetrics %zu\n", telos::scenarios::to_string(outcome.status).c_str(), outcome.metrics.size());

    // The end effector between two goals, the user pushing toward the left one (+y).
    const std::vector<models::Goal> goals = {{"left", {telos::Vec3(0.4, 0.2, 0.1)}},
                                             {"right", {telos::Vec3(0.4, -0.2, 0.1)}}};
    const models::EstimatorBank bank(models::InferenceConfig{});
    models::BankState state = bank.make_state(goals.size());
    std::vector<telos::Twist> autonomy(goals.size());
    // Five steps, 0.1 s apart, the hand moving 1 cm per step toward "left" (+y) as the user
    // pushes that way: the action window fills and the belief follows the motion.
    models::PotentialFieldConfig field;
    field.rotation = false;
    for (int i = 0; i < 5; ++i) {
      models::InferenceInput in;
      in.time_s = 0.1 * (i + 1);
      in.end_effector.position = telos::Vec3(0.4, 0.01 * i, 0.1);
      in.user_twist << 0.0, 0.1, 0.0, 0.0, 0.0, 0.0;
      in.mode = models::ControlMode::kTranslation;
      models::potential_field_twists(in.end_effector, goals, {}, field, autonomy);
      in.autonomy_twists = autonomy;
      in.goals = goals;
      bank.step(in, &state);
    }
    std::printf("p_left %.6f\n", state.belief(models::EstimatorKind::kRbii1).probability(0));
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
