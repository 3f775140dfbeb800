#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/robot/mico_link_shapes.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// A rigid obstacle: a box or an upright-by-default cylinder (local z axis), centred on its pose.
struct SceneObject {
  std::string name;                  ///< unique within the scene
  ShapeKind kind = ShapeKind::kBox;  ///< kBox or kCylinder
  Vec3 size = Vec3::Zero();          ///< box full extents (m); unused for a cylinder
  double radius = 0.0;               ///< cylinder radius (m)
  double height = 0.0;               ///< cylinder height along local z (m)
  Pose pose;                         ///< centre pose in the base frame
};

/// A goal and what it belongs to: the object it grasps (by name), or none for a free goal.
struct SceneGoal {
  Goal goal;
  std::string object;  ///< name of the attached object, "" for a free goal
};

/// The arm's surroundings: a table (a box the arm's base stands on), objects and goals. An
/// immutable, validated description; share it freely (by value or `shared_ptr<const Scene>`).
class Scene {
 public:
  /// An empty scene: no table, no objects, no goals.
  Scene() = default;
  /// Validates and stores a scene. Throws `telos::InputError` naming `source` and the offending
  /// entry on: a non-box table, an empty or duplicate name, a non-finite or non-positive size,
  /// a non-unit orientation, a goal attached to an unknown object, or invalid goals
  /// (`validate_goals`, when there is at least one goal).
  Scene(std::optional<SceneObject> table, std::vector<SceneObject> objects,
        std::vector<SceneGoal> goals, std::string_view source = "scene");

  /// A 1.2 × 1.6 × 0.05 m table whose top is the plane z = 0 (the arm stands on it), centred
  /// 0.35 m in front of the arm (+x). For tests and examples.
  [[nodiscard]] static SceneObject default_table();

  [[nodiscard]] const std::optional<SceneObject>& table() const { return table_; }
  [[nodiscard]] const std::vector<SceneObject>& objects() const { return objects_; }
  [[nodiscard]] const std::vector<SceneGoal>& goals() const { return goals_; }
  /// The goals alone, in order.
  [[nodiscard]] std::vector<Goal> goal_list() const;
  /// The index of the object called `name`, or nothing.
  [[nodiscard]] std::optional<std::size_t> find_object(std::string_view name) const;
  /// The index of the object goal `goal` is attached to, or nothing for a free goal.
  /// @pre `goal < goals().size()`.
  [[nodiscard]] std::optional<std::size_t> goal_object(std::size_t goal) const;

  /// A stable 64-bit hash of the whole content (names, shapes, poses bit for bit, goals): the
  /// key under which plans for this scene are cached.
  [[nodiscard]] std::uint64_t content_hash() const { return hash_; }

  /// This scene with the table, every object and every goal moved by `offset` (m).
  [[nodiscard]] Scene translated(const Vec3& offset) const;

 private:
  std::optional<SceneObject> table_;
  std::vector<SceneObject> objects_;
  std::vector<SceneGoal> goals_;
  std::vector<std::optional<std::size_t>> goal_objects_;
  std::uint64_t hash_ = 0;
};

}  // namespace telos::models
