#include "telos/scenarios/replay_data.hpp"

#include <cmath>
#include <fstream>

#include "telos/core/input_error.hpp"
#include "telos/models/world/scene_shapes.hpp"
#include "telos/scenarios/reference_planning.hpp"

namespace telos::scenarios {

namespace {

using nlohmann::json;

// Poses and paths are drawn, not compared: a micrometre is far below a pixel and keeps the page
// small. Beliefs, α and confidences keep every digit so the page shows the trace's own numbers.
double micro(double x) { return std::round(x * 1e6) / 1e6; }

const char* kind_name(models::ShapeKind kind) {
  switch (kind) {
    case models::ShapeKind::kBox:
      return "box";
    case models::ShapeKind::kCylinder:
      return "cylinder";
    case models::ShapeKind::kCapsule:
      return "capsule";
  }
  return "box";
}

json shape_json(const models::ShapePose& s) {
  json j;
  j["name"] = std::string(s.name);
  j["kind"] = kind_name(s.kind);
  j["radius"] = s.radius;
  j["length"] = s.length;
  j["size"] = {s.box_size.x(), s.box_size.y(), s.box_size.z()};
  return j;
}

// [x, y, z, qx, qy, qz, qw]: the order three.js takes.
void append_pose(const Eigen::Isometry3d& pose, json* out) {
  const Quat q(pose.linear());
  for (int i = 0; i < 3; ++i) out->push_back(micro(pose.translation()[i]));
  for (const double c : {q.x(), q.y(), q.z(), q.w()}) out->push_back(micro(c));
}

std::size_t goal_index(const ReplayTrace& t, std::size_t row, std::size_t column) {
  const std::string& name = t.rows[row][column];
  for (std::size_t g = 0; g < t.goals.size(); ++g) {
    if (t.goals[g] == name) return g;
  }
  throw InputError(InputLocation(t.source, static_cast<int>(row) + 2),
                   "column '" + t.columns[column] + "': unknown goal '" + name + "'");
}

// Index of `text` in `names`, appended when new (first-appearance order).
std::size_t intern(const std::string& text, std::vector<std::string>* names) {
  for (std::size_t i = 0; i < names->size(); ++i) {
    if ((*names)[i] == text) return i;
  }
  names->push_back(text);
  return names->size() - 1;
}

Joints joints_at(const ReplayTrace& t, std::size_t row) {
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = t.number(row, t.at("q" + std::to_string(i + 1)));
  return q;
}

void check_goals(const ReplayTrace& t, const Scenario& s) {
  const auto goals = s.scene.goal_list();
  bool same = goals.size() == t.goals.size();
  for (std::size_t g = 0; same && g < goals.size(); ++g) same = goals[g].name == t.goals[g];
  if (!same) {
    std::string names;
    for (const auto& g : goals) names += (names.empty() ? "" : ", ") + g.name;
    throw InputError(InputLocation(t.source, 1), "the trace's goals are not those of scenario " +
                                                     s.source + " (" + names + ")");
  }
}

json scene_json(const Scenario& s, const models::CollisionModel& model) {
  json j;
  j["objects"] = json::array();
  for (const auto& o : models::scene_shapes(model)) {
    json shape = shape_json(o);
    shape["table"] = o.body.kind == models::BodyRef::Kind::kTable;
    json pose = json::array();
    append_pose(o.pose, &pose);
    shape["pose"] = pose;
    j["objects"].push_back(shape);
  }
  j["goals"] = json::array();
  for (const auto& g : s.scene.goal_list()) {
    const auto& p = g.pose.position;
    j["goals"].push_back(
        {{"name", g.name}, {"position", {micro(p.x()), micro(p.y()), micro(p.z())}}});
  }
  j["links"] = json::array();
  for (const auto& l : models::arm_shapes(model, models::ArmState{}))
    j["links"].push_back(shape_json(l));
  return j;
}

json arm_json(const ReplayTrace& t, const models::CollisionModel& model) {
  json poses = json::array();
  const std::size_t gripper = t.at("gripper");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    json row = json::array();
    for (const auto& l : models::arm_shapes(model, {joints_at(t, r), t.number(r, gripper)})) {
      append_pose(l.pose, &row);
    }
    poses.push_back(std::move(row));
  }
  return poses;
}

json estimators_json(const ReplayTrace& t) {
  json out = json::object();
  for (const auto& e : t.estimators) {
    json p = json::array();
    json map = json::array();
    json confidence = json::array();
    const std::size_t map_column = t.at(e + ".map");
    const std::size_t c_column = t.at(e + ".confidence");
    std::vector<std::size_t> columns;
    for (const auto& g : t.goals) columns.push_back(t.at(e + ".p." + g));
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      json b = json::array();
      for (const std::size_t c : columns) b.push_back(t.number(r, c));
      p.push_back(std::move(b));
      map.push_back(goal_index(t, r, map_column));
      confidence.push_back(t.number(r, c_column));
    }
    out[e] = {{"p", p}, {"map", map}, {"confidence", confidence}};
  }
  return out;
}

json twist_json(const ReplayTrace& t, const std::string& prefix) {
  std::vector<std::size_t> columns;
  for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"})
    columns.push_back(t.at(prefix + axis));
  json out = json::array();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    json v = json::array();
    for (const std::size_t c : columns) v.push_back(micro(t.number(r, c)));
    out.push_back(std::move(v));
  }
  return out;
}

// Per tick: indices into a list of the column's distinct texts (first-appearance order).
void categories_json(const ReplayTrace& t, const std::string& column, const std::string& key,
                     json* out) {
  std::vector<std::string> names;
  json index = json::array();
  if (const auto c = t.find(column)) {
    for (const auto& row : t.rows) index.push_back(intern(row[*c], &names));
  }
  (*out)[key] = index;
  (*out)[key + "_names"] = names;
}

json collisions_json(const ReplayTrace& t) {
  json out = json::array();
  const auto hit = t.find("collision");
  const auto a = t.find("collision_a");
  const auto b = t.find("collision_b");
  if (!hit) return out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][*hit] != "1") continue;
    out.push_back({{"tick", r},
                   {"a", a ? t.rows[r][*a] : std::string()},
                   {"b", b ? t.rows[r][*b] : std::string()}});
  }
  return out;
}

json references_json(const ReplayTrace& t, const Scenario& s, const models::CollisionModel& model,
                     const ReplayDataOptions& options) {
  json out = json::array();
  if (options.references == nullptr) return out;
  const auto goals = s.scene.goal_list();
  const std::size_t truth = t.at("true_goal");
  std::size_t previous = goals.size();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::size_t goal = goal_index(t, r, truth);
    if (goal == previous) continue;
    previous = goal;
    models::ReplanRequest request;
    request.tick = static_cast<std::int64_t>(r);
    request.joints = joints_at(t, r);
    const Eigen::Isometry3d ee = model.kinematics().end_effector(request.joints);
    request.ee_pose.position = ee.translation();
    request.ee_pose.orientation = Quat(ee.linear());
    request.goal_index = goal;
    request.goal_pose = goals[goal].pose;
    const models::ReplanResult plan = options.references->plan(request);
    json path = json::array();
    if (plan.reference) {
      const double length = plan.reference->length_m();
      const auto steps = static_cast<std::size_t>(std::ceil(length / options.path_step_m));
      for (std::size_t i = 0; i <= steps; ++i) {
        const double at = std::min(length, static_cast<double>(i) * options.path_step_m);
        const Vec3 p = plan.reference->look_ahead(request.ee_pose.position, 0.0, at).pose.position;
        path.push_back({micro(p.x()), micro(p.y()), micro(p.z())});
      }
    }
    out.push_back({{"tick", r},
                   {"goal", goal},
                   {"status", std::string(models::replan_status_name(plan.status))},
                   {"note", plan.message},
                   {"path", path}});
  }
  return out;
}

}  // namespace

json replay_data(const ReplayTrace& t, const Scenario& s, const models::CollisionModel& model,
                 const ReplayDataOptions& options) {
  check_goals(t, s);
  json j = scene_json(s, model);
  j["title"] = options.title;
  j["source"] = t.source;
  j["dt"] = s.trial.dt_s;
  j["ticks"] = t.rows.size();
  j["estimators"] = t.estimators;
  j["goal_names"] = t.goals;
  json time = json::array();
  json ee = json::array();
  json alpha = json::array();
  json truth = json::array();
  const std::size_t tc = t.at("t");
  const std::size_t ac = t.at("alpha");
  const std::size_t gc = t.at("true_goal");
  const std::size_t ex = t.at("ee_x");
  const std::size_t ey = t.at("ee_y");
  const std::size_t ez = t.at("ee_z");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    time.push_back(t.number(r, tc));
    ee.push_back({micro(t.number(r, ex)), micro(t.number(r, ey)), micro(t.number(r, ez))});
    alpha.push_back(t.number(r, ac));
    truth.push_back(goal_index(t, r, gc));
  }
  j["t"] = time;
  j["ee"] = ee;
  j["alpha"] = alpha;
  j["true_goal"] = truth;
  j["link_poses"] = arm_json(t, model);
  j["beliefs"] = estimators_json(t);
  j["uh"] = twist_json(t, "uh_");
  j["ub"] = twist_json(t, "ub_");
  categories_json(t, "mode", "mode", &j);
  categories_json(t, "operator", "operator", &j);
  categories_json(t, "assist_goal", "assist_goal", &j);
  j["collisions"] = collisions_json(t);
  j["references"] = references_json(t, s, model, options);
  return j;
}

json replay_data_of(const ReplaySource& source, bool plan_references) {
  std::ifstream in(source.trace);
  if (!in) throw InputError({source.trace.string()}, "cannot read the trace");
  const ReplayTrace trace = read_replay_trace(in, source.trace.string());
  const auto model = models::CollisionModel::make(source.scenario.scene);
  std::unique_ptr<models::ReferenceProvider> references;
  if (plan_references) references = make_reference_provider(source.scenario, model);
  ReplayDataOptions options;
  options.title = source.title;
  options.references = references.get();
  return replay_data(trace, source.scenario, *model, options);
}

}  // namespace telos::scenarios
