#include "telos/scenarios/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>

#include "telos/core/random_stream.hpp"
#include "telos/models/robot/home_pose.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/hex_id.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/input_bounds.hpp"
#include "telos/scenarios/name_rule.hpp"

namespace telos::scenarios {

namespace {

constexpr double kReachM = 0.75;  // farther than this from the shoulder no pose is reachable

Vec3 read_position(const YamlNode& node) { return node.at("position").as_vec3(); }

// A whole count for a message: "1000000", or "1e+300" past 64 bits.
std::string count_text(double n) {
  if (n < 1e18) return std::to_string(static_cast<std::int64_t>(n));
  std::ostringstream os;
  os << n;
  return os.str();
}

// Every coordinate of an object's position, and every extent, within kMaxWorldExtentM.
void check_world_extent(const YamlNode& node, const Vec3& v, std::string_view what) {
  if (v.cwiseAbs().maxCoeff() > kMaxWorldExtentM) {
    std::ostringstream os;
    os << "expected " << what << " of at most " << kMaxWorldExtentM << " m";
    node.fail(os.str());
  }
}

// Names are unique within `items` (objects or goals); the second use is the error.
template <class Item>
void check_unique_names(const std::vector<Item>& items, const std::vector<YamlNode>& nodes,
                        std::string_view what) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (items[i].name == items[j].name) {
        nodes[i].at("name").fail("duplicate " + std::string(what) + " name '" + items[i].name +
                                 "' (also " + nodes[j].path() + ")");
      }
    }
  }
}

TrialSettings read_trial(const YamlNode& node) {
  node.expect_keys({"dt", "time_limit_s", "seed"});
  TrialSettings t;
  if (auto v = node.find("dt")) {
    t.dt_s = v->as_positive();
    if (t.dt_s > 0.1) v->fail("expected a tick of at most 0.1 s, got " + v->as_string());
  }
  if (auto v = node.find("time_limit_s")) t.time_limit_s = v->as_positive();
  if (auto v = node.find("seed")) t.seed = v->as_uint();
  const double ticks = std::ceil(t.time_limit_s / t.dt_s);
  if (!(ticks <= kMaxTicksPerTrial)) {
    // At the value a --set gave, else at the time limit (the file's usual culprit).
    const bool at_dt = !node.has("time_limit_s") ||
                       (node.has("dt") && node.at("dt").location().file.starts_with("--set ") &&
                        !node.at("time_limit_s").location().file.starts_with("--set "));
    node.at(at_dt ? "dt" : "time_limit_s")
        .fail("expected at most " + count_text(kMaxTicksPerTrial) +
              " ticks per trial (time_limit_s / dt), got " + count_text(ticks));
  }
  return t;
}

models::SceneObject read_object(const YamlNode& node, bool is_table) {
  if (is_table) {
    node.expect_keys({"size", "position", "orientation", "rpy"});
  } else {
    node.expect_keys(
        {"name", "shape", "size", "radius", "height", "position", "orientation", "rpy"});
  }
  models::SceneObject o;
  o.name = is_table ? "table" : read_name(node.at("name"));
  const std::string shape = is_table ? "box" : node.at("shape").as_choice({"box", "cylinder"});
  if (shape == "box") {
    o.kind = models::ShapeKind::kBox;
    const auto size = node.at("size");
    o.size = size.as_vec3();
    if (!(o.size.array() > 0.0).all()) size.fail("expected three positive extents (m)");
    check_world_extent(size, o.size, "extents");
    for (const auto* key : {"radius", "height"}) {
      if (node.has(key)) node.at(key).fail("a box has a size, not a " + std::string(key));
    }
  } else {
    o.kind = models::ShapeKind::kCylinder;
    o.radius = node.at("radius").as_positive();
    o.height = node.at("height").as_positive();
    check_world_extent(node.at("radius"), Vec3(o.radius, 0, 0), "a radius");
    check_world_extent(node.at("height"), Vec3(o.height, 0, 0), "a height");
    if (node.has("size")) node.at("size").fail("a cylinder has a radius and a height, not a size");
  }
  o.pose.position = read_position(node);
  check_world_extent(node.at("position"), o.pose.position, "coordinates");
  o.pose.orientation = read_orientation(node);
  return o;
}

// The operator's reaction delay fits its delay line (OperatorState::kDelayCapacity ticks).
void check_reaction_delay(const YamlNode& node, const Scenario& s) {
  const double max_ticks = static_cast<double>(models::OperatorState::kDelayCapacity - 1);
  if (std::round(s.operator_params.reaction_delay_s / s.trial.dt_s) <= max_ticks) return;
  std::optional<YamlNode> at;
  if (const auto params = node.find("params")) at = params->find("reaction_delay_s");
  std::ostringstream os;
  os << "expected a reaction delay of at most " << max_ticks << " ticks ("
     << max_ticks * s.trial.dt_s << " s at dt " << s.trial.dt_s << " s), got "
     << s.operator_params.reaction_delay_s << " s";
  if (at) at->fail(os.str());
  node.fail(os.str() + " (operator.params.reaction_delay_s)");
}

models::Scene read_scene(const YamlNode& root) {
  const auto world = root.at("world");
  world.expect_keys({"table", "objects"});
  std::optional<models::SceneObject> table;
  if (auto t = world.find("table")) table = read_object(*t, true);
  std::vector<models::SceneObject> objects;
  if (auto list = world.find("objects")) {
    const auto items = list->elements();
    if (items.size() > kMaxObjects) {
      list->fail("expected at most " + std::to_string(kMaxObjects) + " objects, got " +
                 std::to_string(items.size()));
    }
    for (const auto& item : items) objects.push_back(read_object(item, false));
    check_unique_names(objects, items, "object");
  }
  const auto goals_node = root.at("goals");
  std::vector<models::SceneGoal> goals;
  const auto goal_items = goals_node.elements();
  if (goal_items.size() > kMaxGoals) {
    goals_node.fail("expected at most " + std::to_string(kMaxGoals) + " goals, got " +
                    std::to_string(goal_items.size()));
  }
  for (const auto& item : goal_items) {
    models::SceneGoal g;
    g.goal = read_goal(item, {"object"});
    if (auto obj = item.find("object")) {
      g.object = obj->as_string();
      bool found = false;
      for (const auto& o : objects) found = found || o.name == g.object;
      if (!found) obj->fail("no object called '" + g.object + "' in world.objects");
    }
    const double reach = (g.goal.pose.position - models::MicoKinematics::shoulder()).norm();
    if (reach > kReachM) {
      item.at("position")
          .fail("the goal is " + std::to_string(reach) +
                " m from the arm's shoulder, beyond its reach of " + std::to_string(kReachM) +
                " m");
    }
    goals.push_back(std::move(g));
  }
  if (goals.empty()) goals_node.fail("expected at least one goal");
  std::vector<models::Goal> plain;
  for (const auto& g : goals) plain.push_back(g.goal);
  check_unique_names(plain, goal_items, "goal");
  return models::Scene(std::move(table), std::move(objects), std::move(goals), root.file());
}

void read_robot(const YamlNode& node, Scenario* s) {
  node.expect_keys({"start", "gripper"});
  if (auto start = node.find("start")) {
    if (start->is_scalar()) {
      if (start->as_choice({"home"}) == "home") s->start = kinova_home();
    } else {
      const auto q = start->as_doubles(6);
      for (int i = 0; i < 6; ++i) s->start[i] = q[static_cast<std::size_t>(i)];
    }
    if (!s->start.allFinite()) start->fail("expected finite joint angles (rad)");
    const models::JointLimits limits;
    for (int i = 0; i < 6; ++i) {
      if (s->start[i] < limits.lower(i) || s->start[i] > limits.upper(i)) {
        start->fail("joint " + std::to_string(i + 1) + " at " + std::to_string(s->start[i]) +
                    " rad is outside its limits [" + std::to_string(limits.lower(i)) + ", " +
                    std::to_string(limits.upper(i)) + "]");
      }
    }
    s->start = models::wrap_joints(s->start);
  }
  if (auto g = node.find("gripper")) s->start_gripper = g->as_double_in(0.0, 1.0);
}

void read_pressure_thresholds(const YamlNode& node, InterfaceThresholds* t) {
  if (auto v = node.find("soft_threshold")) t->soft_threshold = v->as_positive();
  if (auto v = node.find("dead_band_threshold")) t->dead_band_threshold = v->as_positive();
  if (auto v = node.find("hard_threshold")) t->hard_threshold = v->as_positive();
  if (!(t->soft_threshold < t->dead_band_threshold && t->dead_band_threshold < t->hard_threshold &&
        t->hard_threshold < 1.0)) {
    std::ostringstream got;
    got << t->soft_threshold << ", " << t->dead_band_threshold << ", " << t->hard_threshold;
    // Reported at the first threshold given (the one a --set names), else at the section.
    std::optional<YamlNode> at;
    for (const auto* key : {"soft_threshold", "dead_band_threshold", "hard_threshold"}) {
      if (!at) at = node.find(key);
    }
    (at ? *at : node)
        .fail("expected 0 < soft_threshold < dead_band_threshold < hard_threshold < 1, got " +
              got.str());
  }
}

void read_interface(const YamlNode& node, Scenario* s) {
  node.expect_keys({"type", "max_linear", "max_angular", "max_gripper", "dead_zone",
                    "soft_threshold", "dead_band_threshold", "hard_threshold"});
  const std::string type = node.at("type").as_choice({"joystick", "sip-n-puff"});
  s->interface = *models::parse_interface_kind(type);
  if (auto v = node.find("max_linear")) s->speeds.max_linear = v->as_positive();
  if (auto v = node.find("max_angular")) s->speeds.max_angular = v->as_positive();
  if (auto v = node.find("max_gripper")) s->speeds.max_gripper = v->as_positive();
  const bool joystick = s->interface == models::InterfaceKind::kJoystick;
  for (const auto* key : {"soft_threshold", "dead_band_threshold", "hard_threshold"}) {
    if (joystick && node.has(key))
      node.at(key).fail("a pressure threshold of the sip-n-puff, not of the joystick");
  }
  if (!joystick && node.has("dead_zone"))
    node.at("dead_zone").fail("the dead zone of the joystick, not of the sip-n-puff");
  if (auto v = node.find("dead_zone")) {
    s->thresholds.dead_zone = v->as_non_negative();
    if (s->thresholds.dead_zone >= 1.0)
      v->fail("expected a dead zone in [0, 1), got " + v->as_string());
  }
  if (!joystick) read_pressure_thresholds(node, &s->thresholds);
}

void read_operator(const YamlNode& node, const models::Scene& scene, Scenario* s) {
  node.expect_keys({"profile", "model", "log", "goal", "intent", "params"});
  if (auto p = node.find("profile")) {
    s->operator_profile = p->as_choice({"novice", "end-user", "calibrated-gamepad"});
  }
  if (auto m = node.find("model")) {
    s->operator_model = *models::parse_operator_model(
        m->as_choice({"boltzmann", "submovement", "correlated", "log", "device-log"}));
  }
  const bool replay = s->operator_model == models::OperatorModel::kLog ||
                      s->operator_model == models::OperatorModel::kDeviceLog;
  const std::string model(models::operator_model_name(s->operator_model));
  if (auto log = node.find("log")) {
    if (!replay) log->fail("only with model: log or model: device-log");
    s->operator_log = std::filesystem::path(node.file()).parent_path() / log->as_string();
  } else if (replay) {
    node.fail("operator.log: model " + model + " needs a log file");
  }
  s->operator_params = models::OperatorParams::profile(s->operator_profile, node.location());
  if (auto params = node.find("params")) {
    for (const auto& key : params->keys()) {
      const auto value = params->at(key);
      const double v = value.as_double();
      try {
        s->operator_params.set(key, v, value.location());
      } catch (const InputError& e) {
        value.fail(e.message());
      }
    }
  }
  try {
    s->operator_params.validate(s->source);
  } catch (const InputError& e) {
    (node.find("params") ? *node.find("params") : node).fail(e.message());
  }
  check_reaction_delay(node, *s);

  const auto goal_index = [&](const YamlNode& n) {
    const std::string name = n.as_string();
    const auto goals = scene.goal_list();
    const auto i = models::find_goal(goals, name);
    if (!i) {
      std::string names;
      for (const auto& g : goals) names += (names.empty() ? "" : ", ") + g.name;
      n.fail("no goal called '" + name + "'; expected one of: " + names);
    }
    return *i;
  };
  models::IntentDrawOptions draw;
  if (auto g = node.find("goal")) draw.initial_goal = goal_index(*g);
  draw.nominal_duration_s = s->trial.time_limit_s;
  if (auto intent = node.find("intent")) {
    intent->expect_keys({"schedule", "change_probability", "change_window", "nominal_duration_s"});
    if (auto schedule = intent->find("schedule")) {
      for (const auto* key : {"change_probability", "change_window"}) {
        if (intent->has(key))
          intent->at(key).fail("give either a schedule or a change probability");
      }
      std::vector<models::ScriptedIntent> script;
      for (const auto& e : schedule->elements()) {
        e.expect_keys({"goal", "t"});
        script.push_back({goal_index(e.at("goal")), e.at("t").as_non_negative()});
      }
      if (script.empty()) schedule->fail("expected at least one entry");
      try {
        (void)models::IntentSchedule::scripted(script, scene.goals().size(), Clock(s->trial.dt_s),
                                               s->source);
      } catch (const InputError& e) {
        schedule->fail(e.message());
      }
      s->intent = script;
      return;
    }
    if (auto p = intent->find("change_probability"))
      draw.change_probability = p->as_double_in(0, 1);
    if (auto w = intent->find("change_window")) {
      const auto v = w->as_doubles(2);
      if (!(0.0 <= v[0] && v[0] <= v[1] && v[1] <= 1.0)) {
        w->fail("expected [begin, end] fractions with 0 <= begin <= end <= 1");
      }
      draw.change_window_begin = v[0];
      draw.change_window_end = v[1];
    }
    if (auto d = intent->find("nominal_duration_s")) draw.nominal_duration_s = d->as_positive();
  }
  s->intent = draw;
}

void read_assistance(const YamlNode& node, Scenario* s) {
  node.expect_keys({"estimator", "max_linear"});
  if (auto e = node.find("estimator")) {
    const std::string name =
        e->as_choice({"none", "amnesic", "memory", "rbii-1", "rbii-2", "rbii-2-adaptive"});
    if (name != "none") s->assistance.estimator = models::parse_estimator(name);
  }
  if (auto v = node.find("max_linear")) s->assistance.max_linear = v->as_positive();
}

void read_planner(const YamlNode& node, Scenario* s) {
  node.expect_keys({"name", "max_iterations", "approach_offset_m", "seed"});
  if (auto n = node.find("name")) {
    s->planner.name =
        n->as_choice({"RRTConnect", "RRT", "RRTstar", "BiEST", "LazyPRM", "straight-line"});
  }
  if (auto n = node.find("seed")) s->planner.seed = n->as_uint();
  if (auto n = node.find("max_iterations")) {
    s->planner.max_iterations = n->as_int();
    if (s->planner.max_iterations < 1 || s->planner.max_iterations > kMaxPlannerIterations) {
      n->fail("expected a number of iterations in [1, " + std::to_string(kMaxPlannerIterations) +
              "], got " + n->as_string());
    }
  }
  if (auto n = node.find("approach_offset_m")) s->planner.approach_offset_m = n->as_non_negative();
}

// At most one inference step per tick (a faster rate would be rounded to one per tick).
void check_inference_rate(const YamlNode& root, const Scenario& s) {
  const auto fail = [&](const std::string& what) {
    const auto section = root.find("inference");
    if (section && section->has("rate_hz")) section->at("rate_hz").fail(what);
    root.fail(what + " (inference.rate_hz)");
  };
  const double per_tick = 1.0 / s.trial.dt_s;
  if (s.inference.rate_hz > per_tick * (1.0 + 1e-9)) {
    std::ostringstream os;
    os << "expected at most one inference step per tick, 1 / dt = " << per_tick << " Hz, got "
       << s.inference.rate_hz;
    fail(os.str());
  }
}

}  // namespace

Joints kinova_home() { return models::home_joints(); }

Scenario read_scenario(const YamlNode& root) {
  if (root.is_map() && root.has("groups") && root.has("tasks")) {
    throw InputError({root.file()},
                     "this is a study file (it has 'groups' and 'tasks'), not a scenario: run it "
                     "with telos study (docs/study.md)");
  }
  root.expect_keys({"name", "description", "trial", "world", "goals", "robot", "interface",
                    "operator", "inference", "assistance", "planner"});
  root.require_keys({"world", "goals", "interface"});
  Scenario s;
  s.source = root.file();
  if (root.has("name")) {
    s.name = read_name(root.at("name"));
  } else {
    s.name = std::filesystem::path(root.file()).stem().string();
    if (const auto problem = name_problem(s.name)) {
      root.fail("the file's stem is no scenario name (" + *problem + "): give the scenario a name");
    }
  }
  if (auto d = root.find("description")) s.description = d->as_string();
  s.content_hash = hex_id(root.content_hash());
  if (auto t = root.find("trial")) s.trial = read_trial(*t);
  s.scene = read_scene(root);
  for (const auto& goal : root.at("goals").elements()) s.goal_locations.push_back(goal.location());
  s.start = kinova_home();
  if (auto r = root.find("robot")) read_robot(*r, &s);
  read_interface(root.at("interface"), &s);
  if (auto o = root.find("operator")) {
    read_operator(*o, s.scene, &s);
  } else {
    models::IntentDrawOptions draw;
    draw.nominal_duration_s = s.trial.time_limit_s;
    s.intent = draw;
    s.operator_params = models::OperatorParams::novice();
  }
  if (auto i = root.find("inference")) {
    s.inference = read_inference(*i, s.scene.goals().size());
  }
  check_inference_rate(root, s);
  if (auto a = root.find("assistance")) read_assistance(*a, &s);
  if (auto p = root.find("planner")) read_planner(*p, &s);

  // The start must be collision-free in its scene.
  models::CollisionWorld world(s.scene);
  const auto hit = world.collide(models::ArmState{s.start, s.start_gripper});
  if (hit.in_collision) {
    const auto where = root.find("robot") ? root.at("robot") : root;
    where.fail("the start configuration is in collision (" + std::string(hit.pair.name_a) +
               " with " + std::string(hit.pair.name_b) + ")");
  }
  return s;
}

Scenario load_scenario(const std::filesystem::path& path, const std::vector<Override>& overrides) {
  return read_scenario(YamlNode::load_file(path, overrides));
}

}  // namespace telos::scenarios
