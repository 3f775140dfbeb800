// The replay's trace reader, page data and page assembly (docs/replay.md), on small traces
// written here.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/input_error_text.hpp"
#include "telos/models/operator/straight_line_reference.hpp"
#include "telos/models/world/scene_shapes.hpp"
#include "telos/scenarios/replay_data.hpp"
#include "telos/scenarios/replay_page.hpp"
#include "telos/scenarios/replay_trace.hpp"

namespace telos::scenarios {
namespace {

using telos::test::error_of;

const std::vector<std::string> kFiveEstimators = {"amnesic", "memory", "rbii-1", "rbii-2",
                                                  "rbii-2-adaptive"};

// A trace header with the README's columns, `estimators` and goals "near" and "far".
std::string header(const std::vector<std::string>& estimators) {
  std::string h = "t,q1,q2,q3,q4,q5,q6,gripper,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,mode";
  for (const char* a : {"vx", "vy", "vz", "wx", "wy", "wz"}) h += std::string(",uh_") + a;
  h += ",uh_gripper,true_goal,operator";
  for (const auto& e : estimators)
    h += "," + e + ".map," + e + ".confidence," + e + ".p.near," + e + ".p.far";
  h += ",alpha,assist_goal";
  for (const char* a : {"vx", "vy", "vz", "wx", "wy", "wz"}) h += std::string(",ub_") + a;
  return h + ",collision,collision_a,collision_b";
}

// One row at time `t` with joints `q`, true goal `truth`, every estimator believing `p_near`,
// and a collision of `hit_a` with the table when given.
std::string row(double t, const Joints& q, const std::string& truth, double p_near,
                std::size_t estimators, const std::string& hit_a = "") {
  std::ostringstream r;
  r.precision(17);
  r << t;
  for (int i = 0; i < 6; ++i) r << "," << q[i];
  r << ",0.25,0.3,0.1,0.4,1,0,0,0,translation";
  r << ",0.1,0,0,0,0,0,0," << truth << ",moving";
  for (std::size_t e = 0; e < estimators; ++e) {
    r << "," << (p_near >= 0.5 ? "near" : "far") << "," << std::abs(2 * p_near - 1) << "," << p_near
      << "," << 1 - p_near;
  }
  r << ",0.35,near,0.05,0,0,0,0,0";
  r << "," << (hit_a.empty() ? "0,," : "1," + hit_a + ",table");
  return r.str();
}

Scenario two_goal_scenario() {
  Scenario s;
  s.name = "two goals";
  s.source = "two-goals.yaml";
  models::Goal near{"near", Pose{}};
  near.pose.position = Vec3(0.45, 0.0, 0.2);
  models::Goal far{"far", Pose{}};
  far.pose.position = Vec3(0.35, -0.3, 0.25);
  s.scene = models::Scene(models::Scene::default_table(), {}, {{near, ""}, {far, ""}}, "two goals");
  return s;
}

ReplayTrace read(const std::string& text) {
  std::istringstream in(text);
  return read_replay_trace(in, "trace.csv");
}

const Joints kHome = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();

TEST(ReplayTrace, FindsEveryEstimatorAndGoalFromTheColumnsWhateverTheirNumber) {
  const ReplayTrace t = read(header(kFiveEstimators) + "\n" + row(0.0, kHome, "near", 0.5, 5) +
                             "\n" + row(0.01, kHome, "near", 0.6, 5) + "\n");
  EXPECT_EQ(t.estimators, kFiveEstimators);
  EXPECT_EQ(t.goals, (std::vector<std::string>{"near", "far"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.number(1, t.at("rbii-2-adaptive.p.near")), 0.6);
  EXPECT_EQ(t.rows[1][t.at("true_goal")], "near");
}

TEST(ReplayTrace, BadInputIsNamedByFileLineAndColumn) {
  const std::string h = header({"rbii-2"});
  EXPECT_EQ(error_of([] { (void)read(""); }), "trace.csv:1:1: empty trace: expected a header");
  EXPECT_EQ(error_of([&] { (void)read(h + "\n"); }),
            "trace.csv:2:1: the trace has a header but no rows");
  std::string no_alpha = h;
  no_alpha.replace(no_alpha.find(",alpha,"), 7, ",alfa,");
  EXPECT_EQ(error_of([&] { (void)read(no_alpha + "\n"); }),
            "trace.csv:1:1: missing column 'alpha'");
  EXPECT_EQ(error_of([] { (void)read("t,q1\n0,0\n"); }),
            "trace.csv:1:1: no estimator columns: expected at least one '<estimator>.map' column");
  // Row 3: q2 (the third cell, after "0.01," and q1's text) is not a number.
  std::string bad = row(0.01, Joints::Zero(), "near", 0.5, 1);
  bad.replace(bad.find(",0,") + 3, 1, "x");
  EXPECT_EQ(
      error_of([&] { (void)read(h + "\n" + row(0, Joints::Zero(), "near", 0.5, 1) + "\n" + bad); }),
      "trace.csv:3:8: column 'q2': expected a finite number, got 'x'");
  EXPECT_EQ(error_of([&] { (void)read(h + "\n0,1,2\n"); }),
            "trace.csv:2:1: expected " +
                std::to_string(read(h + "\n" + row(0, kHome, "near", 0.5, 1)).columns.size()) +
                " cells as in the header, got 3");
}

TEST(ReplayData, ArmPosesPerTickAreTheCollisionModelsShapesAndBeliefsKeepEveryDigit) {
  const Scenario s = two_goal_scenario();
  const models::CollisionModel model(s.scene);
  Joints q2 = kHome;
  q2[0] += 0.3;
  const ReplayTrace t = read(header(kFiveEstimators) + "\n" + row(0.0, kHome, "near", 0.1, 5) +
                             "\n" + row(0.01, q2, "far", 0.123456789012345678, 5, "hand") + "\n");
  const auto data = replay_data(t, s, model, {"two goals · seed 1", nullptr, 0.01});
  EXPECT_EQ(data["estimators"].size(), 5u);
  EXPECT_EQ(data["ticks"], 2);
  EXPECT_EQ(data["links"].size(), static_cast<std::size_t>(models::kArmBodyCount));
  EXPECT_EQ(data["objects"].size(), 1u);  // the table
  for (std::size_t k = 0; k < 2; ++k) {
    const auto shapes = models::arm_shapes(model, {k == 0 ? kHome : q2, 0.25});
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(data["link_poses"][k][7 * i + a].get<double>(), shapes[i].pose.translation()[a],
                    5.1e-7);
      }
      const Quat qd(data["link_poses"][k][7 * i + 6].get<double>(),
                    data["link_poses"][k][7 * i + 3].get<double>(),
                    data["link_poses"][k][7 * i + 4].get<double>(),
                    data["link_poses"][k][7 * i + 5].get<double>());
      EXPECT_LT(qd.angularDistance(Quat(shapes[i].pose.linear())), 1e-5);
    }
  }
  EXPECT_EQ(data["beliefs"]["rbii-2-adaptive"]["p"][1][0].get<double>(), 0.123456789012345678);
  EXPECT_EQ(data["beliefs"]["memory"]["map"][1], 1);  // "far"
  EXPECT_EQ(data["true_goal"], nlohmann::json({0, 1}));
  ASSERT_EQ(data["collisions"].size(), 1u);
  EXPECT_EQ(data["collisions"][0]["tick"], 1);
  EXPECT_EQ(data["collisions"][0]["a"], "hand");
  EXPECT_EQ(data["collisions"][0]["b"], "table");
  EXPECT_EQ(data["mode_names"], nlohmann::json({"translation"}));
  EXPECT_EQ(data["references"].size(), 0u);
}

TEST(ReplayData, EachStretchOfOneTrueGoalGetsTheReferencePlannedFromItsFirstRow) {
  const Scenario s = two_goal_scenario();
  const models::CollisionModel model(s.scene);
  Joints q2 = kHome;
  q2[0] += 0.3;
  std::string text = header({"rbii-2"}) + "\n" + row(0.0, kHome, "near", 0.5, 1) + "\n" +
                     row(0.01, kHome, "near", 0.5, 1) + "\n" + row(0.02, q2, "far", 0.5, 1) + "\n";
  const models::StraightLineProvider lines;
  const auto data = replay_data(read(text), s, model, {"", &lines, 0.01});
  ASSERT_EQ(data["references"].size(), 2u);
  const auto& second = data["references"][1];
  EXPECT_EQ(second["tick"], 2);
  EXPECT_EQ(second["goal"], 1);
  EXPECT_EQ(second["status"], "ok");
  // A straight line from the end effector at q2 to "far", a point every centimetre and the end.
  const Vec3 from = model.kinematics().end_effector(q2).translation();
  const Vec3 to(0.35, -0.3, 0.25);
  const auto& path = second["path"];
  ASSERT_EQ(path.size(), static_cast<std::size_t>(std::ceil((to - from).norm() / 0.01)) + 1);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(path[0][a].get<double>(), from[a], 1e-6);
    EXPECT_NEAR(path[path.size() - 1][a].get<double>(), to[a], 1e-6);
    EXPECT_NEAR(path[1][a].get<double>(), from[a] + 0.01 * (to - from).normalized()[a], 1e-6);
  }
}

TEST(ReplayData, ATraceOfOtherGoalsOrAnUnknownGoalIsAnError) {
  const Scenario s = two_goal_scenario();
  const models::CollisionModel model(s.scene);
  std::string other = header({"rbii-2"});
  for (std::size_t at = other.find(".p.far"); at != std::string::npos; at = other.find(".p.far")) {
    other.replace(at, 6, ".p.cup");
  }
  EXPECT_EQ(error_of([&] {
              (void)replay_data(read(other + "\n" + row(0, kHome, "near", 0.5, 1)), s, model, {});
            }),
            "trace.csv:1: the trace's goals are not those of scenario two-goals.yaml (near, far)");
  EXPECT_EQ(error_of([&] {
              (void)replay_data(read(header({"rbii-2"}) + "\n" + row(0, kHome, "jar", 0.5, 1)), s,
                                model, {});
            }),
            "trace.csv:2: column 'true_goal': unknown goal 'jar'");
}

TEST(ReplayPage, InlinesEverythingAndNothingClosesItsScriptEarly) {
  ReplayAssets assets;
  assets.page =
      "<title>@TITLE@</title><h1>@TITLE@</h1><script>/*@THREE@*/</script>"
      "<script>const D = /*@DATA@*/;</script><script>/*@SCRIPT@*/</script>";
  assets.three_js = "var THREE = {s: '</script>'};";
  assets.script = "draw(D); // /*@DATA@*/ stays a comment";
  nlohmann::json data = {{"title", "a <b> & \"c\""}, {"note", "</script><script>alert(1)"}};
  const std::string page = replay_html(assets, data);
  EXPECT_EQ(page,
            "<title>a &lt;b&gt; &amp; &quot;c&quot;</title><h1>a &lt;b&gt; &amp; &quot;c&quot;</h1>"
            "<script>var THREE = {s: '<\\/script>'};</script>"
            "<script>const D = {\"note\":\"<\\/script><script>alert(1)\",\"title\":\"a <b> & "
            "\\\"c\\\"\"};</script>"
            "<script>draw(D); // /*@DATA@*/ stays a comment</script>");
  EXPECT_EQ(nlohmann::json::parse(std::string("\"<\\/script>\"")), "</script>");
  // Marker text inside the title or the data is left as it is.
  const std::string tricky = replay_html(assets, {{"title", "/*@DATA@*/ @TITLE@"}});
  EXPECT_EQ(tricky.substr(0, 40), "<title>/*@DATA@*/ @TITLE@</title><h1>/*@");
  EXPECT_NE(tricky.find("const D = {\"title\":\"/*@DATA@*/ @TITLE@\"};"), std::string::npos);
}

}  // namespace
}  // namespace telos::scenarios
