#include "telos/models/world/collision_module.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "models/world/scene_test_support.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::models {
namespace {

namespace fs = std::filesystem;

TEST(CollisionModule, TheEnvironmentNamesTheOnlyCandidate) {
  const char* old = std::getenv("TELOS_COLLISION_MODULE");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("TELOS_COLLISION_MODULE", "/nowhere/collision.so", 1);
  EXPECT_EQ(CollisionModule::candidates(), std::vector<fs::path>{"/nowhere/collision.so"});
  EXPECT_FALSE(CollisionModule::locate().has_value());
  if (old != nullptr) {
    ::setenv("TELOS_COLLISION_MODULE", saved.c_str(), 1);
  } else {
    ::unsetenv("TELOS_COLLISION_MODULE");
  }
}

TEST(CollisionModule, CandidatesAreDistinctAndTheBuildTreeFindsOne) {
  ::unsetenv("TELOS_COLLISION_MODULE");
  const std::vector<fs::path> paths = CollisionModule::candidates();
  ASSERT_GE(paths.size(), 2U);  // at least the configured prefix's and the build tree's
  for (const fs::path& p : paths) {
    EXPECT_EQ(p.filename(), CollisionModule::kFileName) << p;
    EXPECT_TRUE(p.is_absolute()) << p;
    EXPECT_EQ(std::count(paths.begin(), paths.end(), p), 1) << p;
  }
  const auto found = CollisionModule::locate();
  ASSERT_TRUE(found.has_value());
  EXPECT_NE(std::find(paths.begin(), paths.end(), *found), paths.end());
}

// Building a model, a world and asking about a configuration whose every pair is provably apart
// needs no FCL; the first exact answer loads the module, once for the process.
TEST(CollisionModule, OnlyAnExactAnswerLoadsTheModule) {
  ::unsetenv("TELOS_COLLISION_MODULE");
  CollisionWorld w(Scene(std::nullopt, {}, {}, "empty"));
  // Stretched out straight up: no two non-adjacent bodies within a millimetre.
  const Joints up = (Joints() << 0.0, 3.14159, 3.14159, 0.0, 0.0, 0.0).finished();
  CollisionRequest self_only;
  self_only.scene = false;
  EXPECT_FALSE(w.collide(ArmState{up, 0.0}, self_only).in_collision);
  EXPECT_FALSE(CollisionModule::loaded());
  EXPECT_EQ(CollisionModule::ready(), nullptr);
  // Curled up: the hand on the shoulder needs FCL's word.
  const Joints curled = (Joints() << 0.0, 4.96, 0.97, 4.48, 3.79, 3.96).finished();
  EXPECT_TRUE(w.collide(ArmState{curled, 0.0}, self_only).in_collision);
  EXPECT_TRUE(CollisionModule::loaded());
  EXPECT_EQ(CollisionModule::ready(), &CollisionModule::narrowphase());
  CollisionModule::preload();  // once loaded, a no-op
  EXPECT_EQ(CollisionModule::ready(), &CollisionModule::narrowphase());
}

}  // namespace
}  // namespace telos::models
