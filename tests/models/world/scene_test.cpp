#include "telos/models/world/scene.hpp"

#include <gtest/gtest.h>

#include "models/world/scene_test_support.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

using telos::testing::make_box;
using telos::testing::make_cylinder;

TEST(Scene, KeepsObjectsGoalsAndAttachments) {
  const Scene s = telos::testing::tabletop_scene(4);
  ASSERT_TRUE(s.table().has_value());
  EXPECT_EQ(s.objects().size(), 4U);
  EXPECT_EQ(s.goals().size(), 5U);
  EXPECT_EQ(s.goal_list()[0].name, "mug");
  EXPECT_EQ(s.goal_object(0), s.find_object("mug"));
  EXPECT_EQ(s.goal_object(4), std::nullopt);  // the free goal
  EXPECT_EQ(s.find_object("nothing"), std::nullopt);
}

TEST(Scene, RejectsBadInputNamingSourceAndEntry) {
  const auto expect_error = [](auto make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "accepted a bad scene (" << fragment << ")";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("lab.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  const SceneObject box = make_box("box", Vec3(0.1, 0.1, 0.1), Vec3(0.4, 0.0, 0.05));
  expect_error([&] { Scene(std::nullopt, {box, box}, {}, "lab.yaml"); }, "duplicate object name");
  expect_error(
      [&] {
        Scene(std::nullopt, {make_box("flat", Vec3(0.1, 0.0, 0.1), Vec3::Zero())}, {}, "lab.yaml");
      },
      "'flat'");
  expect_error(
      [&] { Scene(std::nullopt, {make_cylinder("c", -0.1, 0.1, Vec3::Zero())}, {}, "lab.yaml"); },
      "'c'");
  SceneObject tilted = box;
  tilted.pose.orientation = Quat(0.5, 0.5, 0.5, 0.6);
  expect_error([&] { Scene(std::nullopt, {tilted}, {}, "lab.yaml"); }, "unit quaternion");
  SceneObject round_table = make_cylinder("table", 0.5, 0.05, Vec3::Zero());
  expect_error([&] { Scene(round_table, {}, {}, "lab.yaml"); }, "table: expected a box");
  const SceneGoal stray{{"g", Pose{}}, "ghost"};
  expect_error([&] { Scene(std::nullopt, {box}, {stray}, "lab.yaml"); }, "unknown object 'ghost'");
  const SceneGoal a{{"same", Pose{}}, ""};
  expect_error([&] { Scene(std::nullopt, {}, {a, a}, "lab.yaml"); }, "duplicate goal name");
}

TEST(Scene, ContentHashSeesEveryBitOfContent) {
  const Scene a = telos::testing::tabletop_scene(4);
  const Scene b = telos::testing::tabletop_scene(4);
  EXPECT_EQ(a.content_hash(), b.content_hash());
  EXPECT_NE(a.content_hash(), telos::testing::tabletop_scene(3).content_hash());
  // One object moved by 1 nm.
  std::vector<SceneObject> objects = a.objects();
  objects[2].pose.position.x() += 1e-9;
  const Scene moved(a.table(), objects, a.goals(), "moved");
  EXPECT_NE(a.content_hash(), moved.content_hash());
  // A goal renamed.
  std::vector<SceneGoal> goals = a.goals();
  goals[0].goal.name = "cup";
  EXPECT_NE(a.content_hash(), Scene(a.table(), a.objects(), goals, "renamed").content_hash());
}

TEST(Scene, TranslatedMovesEverything) {
  const Scene a = telos::testing::tabletop_scene(2);
  const Scene far = a.translated(Vec3(10.0, 0.0, 0.0));
  EXPECT_NEAR(far.table()->pose.position.x(), a.table()->pose.position.x() + 10.0, 1e-12);
  EXPECT_NEAR(far.objects()[1].pose.position.x(), a.objects()[1].pose.position.x() + 10.0, 1e-12);
  EXPECT_NEAR(far.goals()[0].goal.pose.position.x(), a.goals()[0].goal.pose.position.x() + 10.0,
              1e-12);
}

}  // namespace
}  // namespace telos::models
