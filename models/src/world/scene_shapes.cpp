#include "telos/models/world/scene_shapes.hpp"

#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {

ShapePose object_shape(const SceneObject& o, BodyRef body) {
  ShapePose s;
  s.body = body;
  s.name = o.name;
  s.kind = o.kind;
  s.radius = o.radius;
  s.length = o.height;
  s.box_size = o.size;
  s.pose.linear() = o.pose.orientation.toRotationMatrix();
  s.pose.translation() = o.pose.position;
  return s;
}

}  // namespace

std::vector<ShapePose> scene_shapes(const CollisionModel& model) {
  std::vector<ShapePose> out;
  const Scene& scene = model.scene();
  if (scene.table()) out.push_back(object_shape(*scene.table(), {BodyRef::Kind::kTable, 0}));
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    out.push_back(object_shape(scene.objects()[i], {BodyRef::Kind::kObject, static_cast<int>(i)}));
  }
  return out;
}

std::vector<ShapePose> arm_shapes(const CollisionModel& model, const ArmState& state) {
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  LinkFrames frames;
  model.kinematics().link_frames(state.q, &frames);
  ArmBodyPoses poses;
  model.arm().poses(frames, state.gripper, &poses);
  std::vector<ShapePose> out;
  out.reserve(kArmBodyCount);
  for (int i = 0; i < kArmBodyCount; ++i) {
    const LinkShape& link = model.arm().shapes()[static_cast<std::size_t>(i)];
    ShapePose s;
    s.body = {BodyRef::Kind::kArm, i};
    s.name = link.name;
    s.kind = link.kind;
    s.radius = link.radius;
    s.length = link.length;
    s.box_size = link.box_size;
    s.pose = poses[static_cast<std::size_t>(i)];
    out.push_back(s);
  }
  return out;
}

}  // namespace telos::models
