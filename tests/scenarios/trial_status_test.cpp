#include "telos/scenarios/trial_status.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {
namespace {

TEST(TrialStatus, TheTextIsTheDocumentedOne) {
  EXPECT_EQ(to_string(TrialStatus::goal_reached()), "goal-reached");
  EXPECT_EQ(to_string(TrialStatus::time_limit()), "time-limit");
  EXPECT_EQ(to_string(TrialStatus::interrupted()), "interrupted");
  EXPECT_EQ(to_string(TrialStatus::stopped("stop condition")), "stopped: stop condition");
  EXPECT_EQ(to_string(TrialStatus::failed("operator: no reference")),
            "failed: operator: no reference");
  EXPECT_EQ(to_string(TrialStatus::error("boom")), "error: boom");
}

TEST(TrialStatus, ParsingReadsEachForm) {
  EXPECT_EQ(parse_trial_status("goal-reached", "t"), TrialStatus::goal_reached());
  EXPECT_EQ(parse_trial_status("time-limit", "t"), TrialStatus::time_limit());
  EXPECT_EQ(parse_trial_status("interrupted", "t"), TrialStatus::interrupted());
  EXPECT_EQ(parse_trial_status("failed: hil: link lost", "t"),
            TrialStatus::failed("hil: link lost"));
  EXPECT_EQ(parse_trial_status("error: ", "t"), TrialStatus::error(""));
}

TEST(TrialStatus, AnUndocumentedTextIsAnErrorNamingWhere) {
  for (const char* bad : {"", "goal-reached ", "Goal-reached", "failed", "done: x", "stopped", "interrupted: x"}) {
    try {
      (void)parse_trial_status(bad, "results.db: trials row cell 3 trial 4");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("results.db: trials row cell 3 trial 4"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("expected a trial status"), std::string::npos);
    }
  }
}

RC_GTEST_PROP(TrialStatus, ParseIsTheInverseOfToString, (std::uint8_t kind, std::string why)) {
  const auto k = static_cast<TrialStatus::Kind>(kind % 6);
  const bool plain = k == TrialStatus::Kind::kGoalReached || k == TrialStatus::Kind::kTimeLimit ||
                     k == TrialStatus::Kind::kInterrupted;
  const TrialStatus status{k, plain ? std::string() : why};
  RC_ASSERT(parse_trial_status(to_string(status), "property") == status);
}

}  // namespace
}  // namespace telos::scenarios
