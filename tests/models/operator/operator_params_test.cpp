// Operator profiles, per-key overrides and validation messages.
#include "telos/models/operator/operator_params.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(OperatorParams, EndUserIsLessRationalShakierAndSlowerThanNovice) {
  const OperatorParams novice = OperatorParams::profile("novice", {});
  const OperatorParams end_user = OperatorParams::profile("end-user", {});
  EXPECT_LT(end_user.beta_true, novice.beta_true);
  EXPECT_GT(end_user.tremor_sd, novice.tremor_sd);
  EXPECT_GT(end_user.switch_time_joystick_s, novice.switch_time_joystick_s);
  EXPECT_GT(end_user.switch_time_sip_n_puff_s, novice.switch_time_sip_n_puff_s);
  EXPECT_GE(end_user.reaction_delay_s, novice.reaction_delay_s);
  // The defaults the issue names: 0.2 s delay, 0.3 s per button press, 0.6 s per hard puff.
  EXPECT_EQ(novice.reaction_delay_s, 0.2);
  EXPECT_EQ(novice.switch_time_joystick_s, 0.3);
  EXPECT_EQ(novice.switch_time_sip_n_puff_s, 0.6);
  EXPECT_NO_THROW(novice.validate("novice"));
  EXPECT_NO_THROW(end_user.validate("end-user"));
}

TEST(OperatorParams, UnknownProfileIsAnInputError) {
  EXPECT_THAT([] { (void)OperatorParams::profile("expert", InputLocation("s.yaml", 4, 12)); },
              ThrowsMessage<InputError>(HasSubstr("s.yaml:4:12: operator.profile")));
}

TEST(OperatorParams, SetOverridesOneValueByKeyWithOrWithoutPrefix) {
  OperatorParams p = OperatorParams::end_user();
  p.set("operator.beta_true", 7.5, {});
  p.set("tremor_sd", 0.0, {});
  EXPECT_EQ(p.beta_true, 7.5);
  EXPECT_EQ(p.tremor_sd, 0.0);
  EXPECT_EQ(p.reaction_delay_s, OperatorParams::end_user().reaction_delay_s);
  EXPECT_THAT([&] { p.set("operator.bravery", 1.0, InputLocation("s.yaml", 9)); },
              ThrowsMessage<InputError>(HasSubstr("s.yaml:9: unknown operator parameter")));
  // ... and says what was expected: every key, without its "operator." prefix.
  EXPECT_THAT([&] { p.set("reaction_delay", 1.0, InputLocation("s.yaml", 9)); },
              ThrowsMessage<InputError>(HasSubstr(
                  "\"reaction_delay\": expected one of beta_true, reaction_delay_s, tremor_sd")));
  EXPECT_EQ(OperatorParams::keys().size(), 34u);
  for (const auto key : OperatorParams::keys()) EXPECT_NO_THROW(p.set(key, 0.05, {})) << key;
}

TEST(OperatorParams, ValidationNamesTheKey) {
  const std::array<std::pair<std::string_view, double>, 13> bad = {{
      {"operator.beta_true", -1.0},
      {"operator.beta_true", std::numeric_limits<double>::quiet_NaN()},
      {"operator.reaction_delay_s", -0.1},
      {"operator.tremor_bandwidth_hz", 0.0},
      {"operator.mode_hysteresis", 1.0},
      {"operator.press_hold_s", 0.35},  // longer than a 0.3 s joystick switch
      {"operator.correlation_time_s", 0.0},
      {"operator.submovement_count", 2.5},
      {"operator.submovement_count", 0.0},
      {"operator.primary_fraction", 1.5},
      {"operator.idle_rate_per_s", -1.0},
      {"operator.idle_median_s", 0.0},
      {"operator.one_axis_at_a_time", 0.5},
  }};
  for (const auto& [key, value] : bad) {
    OperatorParams p;
    p.set(key, value, {});
    EXPECT_THAT([&] { p.validate("scene.yaml"); },
                ThrowsMessage<InputError>(HasSubstr("scene.yaml: " + std::string(key))))
        << key;
  }
}

}  // namespace
}  // namespace telos::models
