#include "telos/planners/reference_planner.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <thread>

#include "planners/plan_test_support.hpp"
#include "telos/core/input_error.hpp"

namespace telos::planners {
namespace {

using telos::testing::goal_request;
using telos::testing::plan_bytes;

const std::shared_ptr<const models::CollisionModel>& tabletop() {
  static const auto model = models::CollisionModel::make(telos::testing::tabletop_scene(4));
  return model;
}

// Checks a trajectory independently of the planner: starts at the start, ends at the goal pose,
// never exceeds the joint speed limits, and is collision-free at 1 mm steps of every arm point
// (so of the end effector too); the straight approach may touch the goal's object.
void expect_valid_reference(const PlanRequest& request, const PlanResult& result) {
  ASSERT_EQ(result.status, PlanStatus::kExact) << result.message;
  ASSERT_NE(result.trajectory, nullptr);
  const ReferenceTrajectory& t = *result.trajectory;
  const auto s = t.samples();
  EXPECT_EQ(s.front().q, models::wrap_joints(request.start.q));
  const auto [ep, er] = InverseKinematics().error(request.goal, s.back().q);
  EXPECT_LE(ep, 1e-3);
  EXPECT_LE(er, 0.01);
  const models::JointLimits limits;
  models::CollisionWorld world(tabletop());
  models::MotionCheckOptions fine;
  fine.resolution_m = 0.001;
  models::MotionCheckOptions fine_touching = fine;
  fine_touching.request.ignore_object = request.goal_object;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Joints d = models::joint_difference(s[k].q, s[k - 1].q);
    for (int i = 0; i < 6; ++i) {
      ASSERT_LE(std::abs(d[i]), limits.max_speed[i] * t.dt() * (1.0 + 1e-9)) << "tick " << k;
    }
    const bool approaching = s[k - 1].time_s >= t.approach_start_time() - 1e-12;
    const auto m =
        world.check_motion({s[k - 1].q, request.start.gripper}, {s[k].q, request.start.gripper},
                           approaching ? fine_touching : fine);
    ASSERT_FALSE(m.in_collision) << "tick " << k << ": " << m.pair.name_a << "-" << m.pair.name_b;
  }
}

TEST(ReferencePlanner, EveryGoalOfTheTabletopGetsAValidReference) {
  const ReferencePlanner planner(tabletop());
  const auto& scene = tabletop()->scene();
  for (std::size_t g = 0; g < scene.goals().size(); ++g) {
    SCOPED_TRACE(scene.goals()[g].goal.name);
    const PlanRequest request = goal_request(scene, g, 7);
    const PlanResult result = planner.plan(request);
    expect_valid_reference(request, result);
    EXPECT_GE(result.ik_solutions, 1);
  }
}

TEST(ReferencePlanner, TheLastSegmentIsAStraightApproachAlongTheGraspAxis) {
  // The approach starts 0.10 m behind the goal on the goal frame's −z and runs straight to it.
  const ReferencePlanner planner(tabletop());
  const PlanRequest request = goal_request(tabletop()->scene(), 0, 7);
  const PlanResult result = planner.plan(request);
  ASSERT_EQ(result.status, PlanStatus::kExact);
  const ReferenceTrajectory& t = *result.trajectory;
  const Vec3 axis = request.goal.rotation().col(2);
  const Vec3 approach = request.goal.position - 0.10 * axis;
  const Vec3 start = t.at_time(t.approach_start_time()).end_effector.position;
  EXPECT_LT((start - approach).norm(), 1e-3);
  for (const TrajectoryPoint& p : t.samples()) {
    if (p.time_s < t.approach_start_time()) continue;
    const Vec3 off = p.end_effector.position - approach;
    EXPECT_LT((off - off.dot(axis) * axis).norm(), 1e-3) << p.time_s;  // on the line
  }
}

TEST(ReferencePlanner, SameSeedGivesTheSameBytesWhateverRanBefore) {
  const ReferencePlanner planner(tabletop());
  const auto& scene = tabletop()->scene();
  const std::string first = plan_bytes(planner.plan(goal_request(scene, 0, 7)));
  (void)planner.plan(goal_request(scene, 1, 3));
  (void)planner.plan(goal_request(scene, 2, 11));
  EXPECT_EQ(plan_bytes(planner.plan(goal_request(scene, 0, 7))), first);
  // And on other threads, while other plans run.
  std::array<std::string, 3> results;
  std::thread a([&] { results[0] = plan_bytes(planner.plan(goal_request(scene, 0, 7))); });
  std::thread b([&] { results[1] = plan_bytes(planner.plan(goal_request(scene, 3, 5))); });
  std::thread c([&] { results[2] = plan_bytes(planner.plan(goal_request(scene, 0, 7))); });
  a.join();
  b.join();
  c.join();
  EXPECT_EQ(results[0], first);
  EXPECT_EQ(results[2], first);
  // The seed is wired through: different seeds give different paths.
  std::set<std::string> distinct;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    distinct.insert(plan_bytes(planner.plan(goal_request(scene, 0, seed))));
  }
  EXPECT_GT(distinct.size(), 1U);
}

std::string run_probe(int warmup) {
  const std::string command = std::string(TELOS_PLAN_PROBE) + " " + std::to_string(warmup);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  EXPECT_EQ(pclose(pipe), 0);
  return out;
}

TEST(ReferencePlanner, SameSeedGivesTheSameBytesInAnotherProcess) {
  // The probe plans goal 0 with seed 7 after 0 or 3 other plans; this process has planned
  // others too.
  const ReferencePlanner planner(tabletop());
  (void)planner.plan(goal_request(tabletop()->scene(), 2, 1));
  const std::string here = plan_bytes(planner.plan(goal_request(tabletop()->scene(), 0, 7)));
  ASSERT_GT(here.size(), 100U);
  EXPECT_EQ(run_probe(0), here);
  EXPECT_EQ(run_probe(3), here);
}

TEST(ReferencePlanner, UnreachableGoalsAreStatusesNotErrors) {
  const ReferencePlanner planner(tabletop());
  PlanRequest far = goal_request(tabletop()->scene(), 0, 1);
  far.goal.position = Vec3(1.5, 0.0, 0.3);  // twice the reach
  far.goal_object.reset();
  const PlanResult r1 = planner.plan(far);
  EXPECT_EQ(r1.status, PlanStatus::kNoIkSolution) << r1.message;
  EXPECT_EQ(r1.trajectory, nullptr);
  PlanRequest in_table = far;
  in_table.goal = telos::testing::top_grasp(Vec3(0.40, 0.0, -0.10));  // 10 cm into the table
  const PlanResult r2 = planner.plan(in_table);
  EXPECT_EQ(r2.status, PlanStatus::kNoIkSolution) << r2.message;
  EXPECT_EQ(r2.trajectory, nullptr);
}

TEST(ReferencePlanner, StartInCollisionIsReported) {
  const ReferencePlanner planner(tabletop());
  PlanRequest r = goal_request(tabletop()->scene(), 0, 1);
  r.start.q << 0.0, 1.0, 4.0, 0.0, 0.0, 0.0;  // the hand is through the table
  const PlanResult result = planner.plan(r);
  EXPECT_EQ(result.status, PlanStatus::kStartInCollision);
  EXPECT_NE(result.message.find("table"), std::string::npos) << result.message;
}

TEST(ReferencePlanner, TinyBudgetEndsWithoutAnExactPath) {
  // A wall between the start and the mug: no straight joint-space line gets past it, so one
  // iteration cannot connect the trees.
  std::vector<models::SceneObject> objects = tabletop()->scene().objects();
  objects.push_back(telos::testing::make_box("wall", Vec3(0.5, 0.02, 0.6), Vec3(0.45, 0.0, 0.3)));
  const models::Scene walled(tabletop()->scene().table(), objects, tabletop()->scene().goals(),
                             "walled");
  const ReferencePlanner planner(models::CollisionModel::make(walled));
  PlanRequest r = goal_request(walled, 0, 1);
  r.max_iterations = 1;
  const PlanResult result = planner.plan(r);
  EXPECT_TRUE(result.status == PlanStatus::kApproximate || result.status == PlanStatus::kNoPath)
      << plan_status_name(result.status);
  EXPECT_LE(result.iterations, 1U);
  if (result.trajectory) {
    EXPECT_EQ(result.trajectory->samples().front().q, r.start.q);
  }
}

TEST(ReferencePlanner, OtherPlannersByNameAlsoRepeat) {
  const ReferencePlanner planner(tabletop());
  for (const char* name : {"RRT", "BiEST", "LazyPRM", "RRTstar"}) {
    SCOPED_TRACE(name);
    PlanRequest r = goal_request(tabletop()->scene(), 3, 5);
    r.planner = name;
    const PlanResult a = planner.plan(r);
    expect_valid_reference(r, a);
    (void)planner.plan(goal_request(tabletop()->scene(), 0, 9));
    EXPECT_EQ(plan_bytes(planner.plan(r)), plan_bytes(a));
  }
}

TEST(ReferencePlanner, MalformedRequestsThrowInputError) {
  const ReferencePlanner planner(tabletop());
  PlanRequest r = goal_request(tabletop()->scene(), 0, 1);
  r.planner = "PRM*?";
  EXPECT_THROW((void)planner.plan(r), InputError);
  r = goal_request(tabletop()->scene(), 0, 1);
  r.goal.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)planner.plan(r), InputError);
  r = goal_request(tabletop()->scene(), 0, 1);
  r.start.q[2] = 0.1;  // below j3's 35°
  EXPECT_THROW((void)planner.plan(r), InputError);
  r = goal_request(tabletop()->scene(), 0, 1);
  r.goal_object = 42;
  EXPECT_THROW((void)planner.plan(r), InputError);
}

}  // namespace
}  // namespace telos::planners
