#include "telos/planners/planner_module.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "planners/plan_test_support.hpp"
#include "telos/planners/reference_planner.hpp"

namespace telos::planners {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable for one scope and restores what was there.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(PlannerModule, TheEnvironmentNamesTheOnlyCandidate) {
  const ScopedEnv env("TELOS_PLANNER_MODULE", "/nowhere/module.so");
  EXPECT_EQ(PlannerModule::candidates(), std::vector<fs::path>{"/nowhere/module.so"});
  EXPECT_FALSE(PlannerModule::locate().has_value());
}

TEST(PlannerModule, CandidatesAreDistinctModulesAndTheBuildTreeFindsOne) {
  ::unsetenv("TELOS_PLANNER_MODULE");
  const std::vector<fs::path> paths = PlannerModule::candidates();
  ASSERT_GE(paths.size(), 2U);  // at least the configured prefix's and the build tree's
  for (std::size_t i = 0; i < paths.size(); ++i) {
    EXPECT_EQ(paths[i].filename(), PlannerModule::kFileName) << paths[i];
    EXPECT_TRUE(paths[i].is_absolute()) << paths[i];
    EXPECT_EQ(std::count(paths.begin(), paths.end(), paths[i]), 1) << paths[i];
  }
  // This test program runs in the build tree: the module built with it is found.
  const auto found = PlannerModule::locate();
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(fs::is_regular_file(*found));
  EXPECT_NE(std::find(paths.begin(), paths.end(), *found), paths.end());
}

TEST(PlannerModule, APlanThatSearchesLoadsTheModuleAndGetsAPath) {
  ::unsetenv("TELOS_PLANNER_MODULE");
  const ReferencePlanner planner(models::CollisionModel::make(telos::testing::tabletop_scene(4)));
  const PlanResult result =
      planner.plan(telos::testing::goal_request(planner.model().scene(), 0, 3));
  ASSERT_EQ(result.status, PlanStatus::kExact) << result.message;
  EXPECT_GT(result.iterations, 0U);  // the search ran (in the module)
  EXPECT_TRUE(PlannerModule::loaded());
  // Loaded once, for the process: the same search every time.
  EXPECT_EQ(&PlannerModule::search(), &PlannerModule::search());
}

}  // namespace
}  // namespace telos::planners
