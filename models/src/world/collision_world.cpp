#include "telos/models/world/collision_world.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/models/robot/joint_limits.hpp"

namespace telos::models {

using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

struct CollisionModel::Geometry {
  std::array<GeometryPtr, kArmBodyCount> arm;
  GeometryPtr table;
  std::vector<GeometryPtr> objects;
  std::vector<Eigen::Isometry3d> object_poses;
  Eigen::Isometry3d table_pose = Eigen::Isometry3d::Identity();
};

namespace {

GeometryPtr make_shape(ShapeKind kind, double radius, double length, const Vec3& box) {
  switch (kind) {
    case ShapeKind::kBox:
      return std::make_shared<fcl::Boxd>(box.x(), box.y(), box.z());
    case ShapeKind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(radius, length);
    case ShapeKind::kCapsule:
      return std::make_shared<fcl::Capsuled>(radius, length);
  }
  TELOS_CHECK(false, "unknown shape kind");
  return nullptr;
}

GeometryPtr make_object_shape(const SceneObject& o) {
  return make_shape(o.kind, o.radius, o.height, o.size);
}

Eigen::Isometry3d to_isometry(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.normalized().toRotationMatrix();
  t.translation() = p.position;
  return t;
}

// Which pairs a query looks at. The base stands on the table, so that pair never counts.
bool skipped(const MicoLinkShapes& arm, const CollisionRequest& request, BodyRef a, BodyRef b) {
  if (b.kind == BodyRef::Kind::kArm) return !request.self || arm.adjacent(a.index, b.index);
  if (!request.scene) return true;
  if (b.kind == BodyRef::Kind::kTable) return a.index == MicoLinkShapes::kBase;
  return request.ignore_object && static_cast<std::size_t>(b.index) == *request.ignore_object;
}

// Orders a pair arm-first (the arm manager's objects are always arm bodies; a self pair keeps
// the lower index first).
bool ordered(BodyRef& a, BodyRef& b) {
  if (a.kind != BodyRef::Kind::kArm || (b.kind == BodyRef::Kind::kArm && b.index < a.index)) {
    std::swap(a, b);
    return true;
  }
  return false;
}

struct CollideData {
  const MicoLinkShapes* arm = nullptr;
  const CollisionRequest* request = nullptr;
  bool hit = false;
  BodyRef a;
  BodyRef b;
};

bool collide_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<CollideData*>(cdata);
  if (data->hit) return true;
  BodyRef a = *static_cast<const BodyRef*>(o1->getUserData());
  BodyRef b = *static_cast<const BodyRef*>(o2->getUserData());
  ordered(a, b);
  if (skipped(*data->arm, *data->request, a, b)) return false;
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, request, result);
  if (result.isCollision()) {
    data->hit = true;
    data->a = a;
    data->b = b;
    return true;
  }
  return false;
}

struct DistanceData {
  const MicoLinkShapes* arm = nullptr;
  const CollisionRequest* request = nullptr;
  double best = std::numeric_limits<double>::infinity();
  BodyRef a;
  BodyRef b;
  Vec3 point_a = Vec3::Zero();
  Vec3 point_b = Vec3::Zero();
};

bool distance_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata,
                       double& dist) {
  auto* data = static_cast<DistanceData*>(cdata);
  BodyRef a = *static_cast<const BodyRef*>(o1->getUserData());
  BodyRef b = *static_cast<const BodyRef*>(o2->getUserData());
  const bool swapped = ordered(a, b);
  if (!skipped(*data->arm, *data->request, a, b)) {
    const fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;  // fresh per pair: a reused result can report a stale distance
    fcl::distance(o1, o2, request, result);
    if (result.min_distance < data->best) {
      data->best = result.min_distance;
      data->a = a;
      data->b = b;
      data->point_a = result.nearest_points[swapped ? 1 : 0];
      data->point_b = result.nearest_points[swapped ? 0 : 1];
    }
  }
  dist = data->best;
  return false;
}

}  // namespace

CollisionModel::CollisionModel(Scene scene)
    : scene_(std::move(scene)), geometry_(std::make_unique<Geometry>()) {
  for (int i = 0; i < kArmBodyCount; ++i) {
    const LinkShape& s = arm_.shapes()[static_cast<std::size_t>(i)];
    geometry_->arm[static_cast<std::size_t>(i)] =
        make_shape(s.kind, s.radius, s.length, s.box_size);
  }
  if (scene_.table()) {
    geometry_->table = make_object_shape(*scene_.table());
    geometry_->table_pose = to_isometry(scene_.table()->pose);
  }
  for (const SceneObject& o : scene_.objects()) {
    geometry_->objects.push_back(make_object_shape(o));
    geometry_->object_poses.push_back(to_isometry(o.pose));
  }
}

CollisionModel::~CollisionModel() = default;

std::shared_ptr<const CollisionModel> CollisionModel::make(Scene scene) {
  return std::make_shared<const CollisionModel>(std::move(scene));
}

std::string_view CollisionModel::name(BodyRef body) const {
  switch (body.kind) {
    case BodyRef::Kind::kArm:
      return arm_.shapes().at(static_cast<std::size_t>(body.index)).name;
    case BodyRef::Kind::kTable:
      return scene_.table() ? std::string_view(scene_.table()->name) : std::string_view();
    case BodyRef::Kind::kObject:
      return scene_.objects().at(static_cast<std::size_t>(body.index)).name;
    case BodyRef::Kind::kNone:
      break;
  }
  return {};
}

struct CollisionWorld::Objects {
  // Tags first: collision objects point at them through their user data.
  std::vector<BodyRef> tags;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> arm;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> scene;
  fcl::DynamicAABBTreeCollisionManagerd arm_manager;
  fcl::DynamicAABBTreeCollisionManagerd scene_manager;

  explicit Objects(const CollisionModel& model) {
    const CollisionModel::Geometry& g = model.geometry();
    tags.reserve(static_cast<std::size_t>(kArmBodyCount) + 1 + g.objects.size());
    for (int i = 0; i < kArmBodyCount; ++i) {
      tags.push_back({BodyRef::Kind::kArm, i});
      arm.push_back(std::make_unique<fcl::CollisionObjectd>(g.arm[static_cast<std::size_t>(i)]));
      arm.back()->setUserData(&tags.back());
    }
    if (g.table) {
      tags.push_back({BodyRef::Kind::kTable, 0});
      scene.push_back(std::make_unique<fcl::CollisionObjectd>(g.table, g.table_pose));
      scene.back()->setUserData(&tags.back());
    }
    for (std::size_t i = 0; i < g.objects.size(); ++i) {
      tags.push_back({BodyRef::Kind::kObject, static_cast<int>(i)});
      scene.push_back(std::make_unique<fcl::CollisionObjectd>(g.objects[i], g.object_poses[i]));
      scene.back()->setUserData(&tags.back());
    }
    for (auto& o : arm) arm_manager.registerObject(o.get());
    for (auto& o : scene) scene_manager.registerObject(o.get());
    arm_manager.setup();
    scene_manager.setup();
  }
};

CollisionWorld::CollisionWorld(std::shared_ptr<const CollisionModel> model)
    : model_(std::move(model)) {
  TELOS_CHECK(model_ != nullptr, "collision world needs a model");
  objects_ = std::make_unique<Objects>(*model_);
  set_state(ArmState{});
}

CollisionWorld::CollisionWorld(Scene scene)
    : CollisionWorld(CollisionModel::make(std::move(scene))) {}

CollisionWorld::~CollisionWorld() = default;

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : model_(other.model_), objects_(std::make_unique<Objects>(*other.model_)) {
  set_state(other.state_);
}

CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) {
    model_ = other.model_;
    objects_ = std::make_unique<Objects>(*model_);
    set_state(other.state_);
  }
  return *this;
}

CollisionWorld::CollisionWorld(CollisionWorld&& other) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&& other) noexcept = default;

void CollisionWorld::set_state(const ArmState& state) {
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  state_ = state;
  model_->kinematics().link_frames(state.q, &frames_);
  model_->arm().poses(frames_, state.gripper, &poses_);
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    objects_->arm[i]->setTransform(poses_[i]);
    objects_->arm[i]->computeAABB();
  }
  objects_->arm_manager.update();
}

BodyPair CollisionWorld::make_pair(BodyRef a, BodyRef b) const {
  return {a, b, model_->name(a), model_->name(b)};
}

CollisionResult CollisionWorld::collide(const CollisionRequest& request) const {
  CollideData data;
  data.arm = &model_->arm();
  data.request = &request;
  if (request.scene && !objects_->scene.empty()) {
    objects_->arm_manager.collide(&objects_->scene_manager, &data, collide_callback);
  }
  if (!data.hit && request.self) objects_->arm_manager.collide(&data, collide_callback);
  CollisionResult result;
  result.in_collision = data.hit;
  if (data.hit) result.pair = make_pair(data.a, data.b);
  return result;
}

CollisionResult CollisionWorld::collide(const ArmState& state, const CollisionRequest& request) {
  set_state(state);
  return collide(request);
}

DistanceResult CollisionWorld::distance(const CollisionRequest& request) const {
  DistanceData data;
  data.arm = &model_->arm();
  data.request = &request;
  if (request.scene && !objects_->scene.empty()) {
    objects_->arm_manager.distance(&objects_->scene_manager, &data, distance_callback);
  }
  if (request.self) objects_->arm_manager.distance(&data, distance_callback);

  DistanceResult result;
  const CollisionResult hit = collide(request);
  result.in_collision = hit.in_collision;
  if (hit.in_collision) {
    // FCL's distance and collision tests can disagree at contact; the collision test decides.
    if (data.best < 0.0) {
      result.distance = data.best;
      result.pair = make_pair(data.a, data.b);
    } else {
      result.distance = -1e-9;
      result.pair = hit.pair;
    }
    return result;
  }
  if (data.a.kind == BodyRef::Kind::kNone) return result;
  result.distance = std::max(data.best, 0.0);
  result.pair = make_pair(data.a, data.b);
  result.point_a = data.point_a;
  result.point_b = data.point_b;
  return result;
}

DistanceResult CollisionWorld::distance(const ArmState& state, const CollisionRequest& request) {
  set_state(state);
  return distance(request);
}

MotionCheckResult CollisionWorld::check_motion(const ArmState& from, const ArmState& to,
                                               const MotionCheckOptions& options) {
  TELOS_CHECK(std::isfinite(options.resolution_m) && options.resolution_m > 0.0,
              "motion resolution must be positive");
  const Joints dq = joint_difference(to.q, from.q);
  // Fingertips move at most ~6 cm over the whole closure range.
  const double sweep = MicoLinkShapes::sweep_radius().dot(dq.cwiseAbs()) +
                       0.06 * std::abs(to.gripper - from.gripper);
  const int steps = std::max(1, static_cast<int>(std::ceil(sweep / options.resolution_m)));
  MotionCheckResult result;
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    ArmState s;
    s.q = k == steps ? to.q : wrap_joints(from.q + f * dq);
    s.gripper = k == steps ? to.gripper : from.gripper + f * (to.gripper - from.gripper);
    const CollisionResult c = collide(s, options.request);
    ++result.samples;
    if (c.in_collision) {
      result.in_collision = true;
      result.fraction = f;
      result.pair = c.pair;
      return result;
    }
  }
  return result;
}

std::optional<CollisionEvent> CollisionWorld::check_tick(const ArmState& from, const ArmState& to,
                                                         std::int64_t tick,
                                                         const MotionCheckOptions& options) {
  const MotionCheckResult m = check_motion(from, to, options);
  if (!m.in_collision) return std::nullopt;
  return CollisionEvent{tick, m.pair};
}

}  // namespace telos::models
