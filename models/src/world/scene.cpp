#include "telos/models/world/scene.hpp"

#include <bit>
#include <cmath>
#include <set>

#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::models {

namespace {

void validate_object(const SceneObject& o, const InputLocation& where, std::string_view what) {
  const std::string label = std::string(what) + " '" + o.name + "'";
  if (o.name.empty()) throw InputError(where, std::string(what) + ": expected a non-empty name");
  if (o.kind == ShapeKind::kBox) {
    if (!o.size.allFinite() || (o.size.array() <= 0.0).any()) {
      throw InputError(where, label + ": expected a box size with three positive finite extents");
    }
  } else if (o.kind == ShapeKind::kCylinder) {
    if (!std::isfinite(o.radius) || !std::isfinite(o.height) || o.radius <= 0.0 ||
        o.height <= 0.0) {
      throw InputError(where, label + ": expected a cylinder with positive finite radius, height");
    }
  } else {
    throw InputError(where, label + ": expected a box or a cylinder");
  }
  if (!o.pose.position.allFinite()) {
    throw InputError(where, label + ": expected a finite position");
  }
  if (!o.pose.orientation.coeffs().allFinite() ||
      std::abs(o.pose.orientation.norm() - 1.0) > 1e-6) {
    throw InputError(where, label + ": expected a unit quaternion orientation");
  }
}

struct Hasher {
  std::uint64_t h = 0x7e105ce9e5ca1e00ULL;
  void add(std::uint64_t x) { h = mix64(h ^ x); }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x)); }
  void add(std::string_view s) {
    add(static_cast<std::uint64_t>(s.size()));
    add(hash_name(s));
  }
  void add(const Pose& p) {
    for (int i = 0; i < 3; ++i) add(p.position[i]);
    for (int i = 0; i < 4; ++i) add(p.orientation.coeffs()[i]);
  }
  void add(const SceneObject& o) {
    add(std::string_view(o.name));
    add(static_cast<std::uint64_t>(o.kind));
    for (int i = 0; i < 3; ++i) add(o.size[i]);
    add(o.radius);
    add(o.height);
    add(o.pose);
  }
};

}  // namespace

Scene::Scene(std::optional<SceneObject> table, std::vector<SceneObject> objects,
             std::vector<SceneGoal> goals, std::string_view source)
    : table_(std::move(table)), objects_(std::move(objects)), goals_(std::move(goals)) {
  const InputLocation where{std::string(source)};
  if (table_) {
    validate_object(*table_, where, "table");
    if (table_->kind != ShapeKind::kBox) throw InputError(where, "table: expected a box");
  }
  std::set<std::string_view> names;
  for (const SceneObject& o : objects_) {
    validate_object(o, where, "object");
    if (!names.insert(o.name).second) {
      throw InputError(where, "object: duplicate object name '" + o.name + "'");
    }
  }
  if (!goals_.empty()) {
    const std::vector<Goal> list = goal_list();
    validate_goals(list, source);
  }
  for (const SceneGoal& g : goals_) {
    if (g.object.empty()) {
      goal_objects_.emplace_back();
      continue;
    }
    const auto index = find_object(g.object);
    if (!index) {
      throw InputError(where,
                       "goal '" + g.goal.name + "': attached to unknown object '" + g.object + "'");
    }
    goal_objects_.emplace_back(index);
  }

  Hasher h;
  h.add(static_cast<std::uint64_t>(table_.has_value()));
  if (table_) h.add(*table_);
  h.add(static_cast<std::uint64_t>(objects_.size()));
  for (const SceneObject& o : objects_) h.add(o);
  h.add(static_cast<std::uint64_t>(goals_.size()));
  for (const SceneGoal& g : goals_) {
    h.add(std::string_view(g.goal.name));
    h.add(g.goal.pose);
    h.add(std::string_view(g.object));
  }
  hash_ = h.h;
}

SceneObject Scene::default_table() {
  SceneObject t;
  t.name = "table";
  t.kind = ShapeKind::kBox;
  t.size = Vec3(1.2, 1.6, 0.05);
  t.pose.position = Vec3(0.35, 0.0, -0.025);
  return t;
}

std::vector<Goal> Scene::goal_list() const {
  std::vector<Goal> list;
  list.reserve(goals_.size());
  for (const SceneGoal& g : goals_) list.push_back(g.goal);
  return list;
}

std::optional<std::size_t> Scene::find_object(std::string_view name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> Scene::goal_object(std::size_t goal) const {
  return goal_objects_.at(goal);
}

Scene Scene::translated(const Vec3& offset) const {
  std::optional<SceneObject> table = table_;
  if (table) table->pose.position += offset;
  std::vector<SceneObject> objects = objects_;
  for (SceneObject& o : objects) o.pose.position += offset;
  std::vector<SceneGoal> goals = goals_;
  for (SceneGoal& g : goals) g.goal.pose.position += offset;
  return Scene(std::move(table), std::move(objects), std::move(goals), "translated scene");
}

}  // namespace telos::models
