#pragma once
// A tabletop scene shared by the world and planner tests and benchmarks.

#include <string>
#include <utility>
#include <vector>

#include "telos/models/world/scene.hpp"

namespace telos::testing {

inline models::SceneObject make_box(std::string name, const Vec3& size, const Vec3& centre) {
  models::SceneObject o;
  o.name = std::move(name);
  o.kind = models::ShapeKind::kBox;
  o.size = size;
  o.pose.position = centre;
  return o;
}

inline models::SceneObject make_cylinder(std::string name, double radius, double height,
                                         const Vec3& centre) {
  models::SceneObject o;
  o.name = std::move(name);
  o.kind = models::ShapeKind::kCylinder;
  o.radius = radius;
  o.height = height;
  o.pose.position = centre;
  return o;
}

/// A side grasp at `p`: approach axis (z of the end effector) along +x, fingers closing along y.
inline Pose side_grasp(const Vec3& p) {
  Mat3 r;
  r.col(0) = Vec3(0.0, 0.0, -1.0);
  r.col(1) = Vec3(0.0, 1.0, 0.0);
  r.col(2) = Vec3(1.0, 0.0, 0.0);
  Pose pose;
  pose.position = p;
  pose.orientation = Quat(r);
  return pose;
}

/// A top grasp at `p`: approach axis pointing down, fingers closing along y.
inline Pose top_grasp(const Vec3& p) {
  Mat3 r;
  r.col(0) = Vec3(-1.0, 0.0, 0.0);
  r.col(1) = Vec3(0.0, 1.0, 0.0);
  r.col(2) = Vec3(0.0, 0.0, -1.0);
  Pose pose;
  pose.position = p;
  pose.orientation = Quat(r);
  return pose;
}

/// The default table with `object_count` (up to 6) objects in front of the arm, and one goal
/// per object (the first four: side grasps of the mug and the can, top grasps of the box and the
/// block), plus a free goal.
inline models::Scene tabletop_scene(int object_count = 4) {
  std::vector<models::SceneObject> all = {
      make_cylinder("mug", 0.04, 0.10, Vec3(0.45, 0.15, 0.05)),
      make_box("box", Vec3(0.06, 0.06, 0.12), Vec3(0.45, -0.15, 0.06)),
      make_cylinder("can", 0.033, 0.12, Vec3(0.35, 0.32, 0.06)),
      make_box("block", Vec3(0.05, 0.05, 0.05), Vec3(0.55, 0.0, 0.025)),
      make_cylinder("bottle", 0.035, 0.20, Vec3(0.30, -0.35, 0.10)),
      make_box("book", Vec3(0.20, 0.15, 0.03), Vec3(0.62, 0.30, 0.015)),
  };
  std::vector<models::SceneObject> objects(all.begin(), all.begin() + object_count);
  std::vector<models::SceneGoal> goals;
  const auto add = [&](const char* name, const Pose& pose, const char* object) {
    for (const auto& o : objects) {
      if (o.name == object) goals.push_back({{name, pose}, object});
    }
  };
  add("mug", side_grasp(Vec3(0.45, 0.15, 0.05)), "mug");
  add("box", top_grasp(Vec3(0.45, -0.15, 0.12)), "box");
  add("can", side_grasp(Vec3(0.35, 0.32, 0.06)), "can");
  add("block", top_grasp(Vec3(0.55, 0.0, 0.05)), "block");
  goals.push_back({{"free", side_grasp(Vec3(0.35, -0.05, 0.30))}, ""});
  return models::Scene(models::Scene::default_table(), std::move(objects), std::move(goals),
                       "tabletop test scene");
}

}  // namespace telos::testing
