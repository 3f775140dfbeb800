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
  // The same shapes for distance bounds: the arm's at identity (posed per query), the scene's
  // in its slot order (table first when there is one) at their poses.
  std::array<ConvexBody, kArmBodyCount> arm_convex;
  std::vector<ConvexBody> scene_convex;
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

ConvexBody convex(ShapeKind kind, double radius, double length, const Vec3& box,
                  const Eigen::Isometry3d& pose) {
  ConvexBody b;
  b.kind = kind;
  b.half = 0.5 * box;
  b.radius = radius;
  b.half_length = 0.5 * length;
  b.pose = pose;
  return b;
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

// The order in which colliding pairs are reported: the arm body farthest out first (for a self
// pair its outer body, then its inner one, farther out first), then the table before the objects,
// objects by index. The broadphase visits pairs in an order that depends on its trees' history,
// so the first pair it finds is not a function of the configuration; the first in this order is.
bool before(BodyRef a, BodyRef b, BodyRef best_a, BodyRef best_b) {
  const bool self = b.kind == BodyRef::Kind::kArm;
  const int outer = self ? b.index : a.index;
  const int best_outer = self ? best_b.index : best_a.index;
  if (outer != best_outer) return outer > best_outer;
  if (self) return a.index > best_a.index;
  if (b.kind != best_b.kind) return b.kind < best_b.kind;
  return b.index < best_b.index;
}

bool collide_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<CollideData*>(cdata);
  BodyRef a = *static_cast<const BodyRef*>(o1->getUserData());
  BodyRef b = *static_cast<const BodyRef*>(o2->getUserData());
  ordered(a, b);
  if (skipped(*data->arm, *data->request, a, b)) return false;
  if (data->hit && !before(a, b, data->a, data->b)) return false;
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: no per-call allocation
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, request, result);
  if (result.isCollision()) {
    data->hit = true;
    data->a = a;
    data->b = b;
  }
  return false;  // on to every other pair: a lower one may collide too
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
    : scene_(std::move(scene)),
      pairs_(arm_, scene_.table().has_value(), scene_.objects().size()),
      geometry_(std::make_unique<Geometry>()) {
  for (int i = 0; i < kArmBodyCount; ++i) {
    const LinkShape& s = arm_.shapes()[static_cast<std::size_t>(i)];
    geometry_->arm[static_cast<std::size_t>(i)] =
        make_shape(s.kind, s.radius, s.length, s.box_size);
    geometry_->arm_convex[static_cast<std::size_t>(i)] =
        convex(s.kind, s.radius, s.length, s.box_size, Eigen::Isometry3d::Identity());
  }
  const auto add_scene_convex = [&](const SceneObject& o, const Eigen::Isometry3d& pose) {
    geometry_->scene_convex.push_back(convex(o.kind, o.radius, o.height, o.size, pose));
  };
  if (scene_.table()) {
    geometry_->table = make_object_shape(*scene_.table());
    geometry_->table_pose = to_isometry(scene_.table()->pose);
    add_scene_convex(*scene_.table(), geometry_->table_pose);
  }
  for (const SceneObject& o : scene_.objects()) {
    geometry_->objects.push_back(make_object_shape(o));
    geometry_->object_poses.push_back(to_isometry(o.pose));
    add_scene_convex(o, geometry_->object_poses.back());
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

  // The body on the far side of a tracked pair.
  [[nodiscard]] BodyRef tag_of(const TrackedPair& t) const {
    return t.self ? BodyRef{BodyRef::Kind::kArm, t.other}
                  : *static_cast<const BodyRef*>(
                        scene[static_cast<std::size_t>(t.other)]->getUserData());
  }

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
  bounds_ = CollisionBounds(model_->pairs().size());
  set_state(ArmState{});
}

CollisionWorld::CollisionWorld(Scene scene)
    : CollisionWorld(CollisionModel::make(std::move(scene))) {}

CollisionWorld::~CollisionWorld() = default;

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : model_(other.model_),
      objects_(std::make_unique<Objects>(*other.model_)),
      bounds_(other.bounds_) {
  set_state(other.state_);
}

CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) {
    model_ = other.model_;
    objects_ = std::make_unique<Objects>(*model_);
    bounds_ = other.bounds_;
    set_state(other.state_);
  }
  return *this;
}

CollisionWorld::CollisionWorld(CollisionWorld&& other) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&& other) noexcept = default;

void CollisionWorld::set_state(const ArmState& state) {
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  state_ = state;
  synced_ = false;
  sync();
}

void CollisionWorld::sync() const {
  if (synced_) return;
  model_->kinematics().link_frames(state_.q, &frames_);
  model_->arm().poses(frames_, state_.gripper, &poses_);
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    objects_->arm[i]->setTransform(poses_[i]);
    objects_->arm[i]->computeAABB();
  }
  objects_->arm_manager.update();
  synced_ = true;
}

BodyPair CollisionWorld::make_pair(BodyRef a, BodyRef b) const {
  return {a, b, model_->name(a), model_->name(b)};
}

CollisionResult CollisionWorld::collide(const CollisionRequest& request) const {
  sync();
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
  sync();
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
  TELOS_CHECK(from.q.allFinite() && std::isfinite(from.gripper) && to.q.allFinite() &&
                  std::isfinite(to.gripper),
              "arm state must be finite");
  const Joints dq = joint_difference(to.q, from.q);
  // Fingertips move at most ~6 cm over the whole closure range.
  const double sweep = MicoLinkShapes::sweep_radius().dot(dq.cwiseAbs()) +
                       0.06 * std::abs(to.gripper - from.gripper);
  const int steps = std::max(1, static_cast<int>(std::ceil(sweep / options.resolution_m)));
  return options.method == MotionCheckMethod::kExhaustive
             ? exhaustive_motion(from, dq, to, steps, options.request)
             : bounded_motion(from, dq, to, steps, options.request);
}

namespace {

// Sample k of `steps` on the straight joint-space path from → to (k = steps is `to` itself).
ArmState motion_sample(const ArmState& from, const Joints& dq, const ArmState& to, int k,
                       int steps) {
  if (k == steps) return to;
  const double f = static_cast<double>(k) / steps;
  return {wrap_joints(from.q + f * dq), from.gripper + f * (to.gripper - from.gripper)};
}

// `result` ending at sample k of `steps`, which collides as `c` says.
MotionCheckResult collided(MotionCheckResult result, const CollisionResult& c, int k, int steps) {
  result.in_collision = true;
  result.fraction = static_cast<double>(k) / steps;
  result.pair = c.pair;
  return result;
}

// A bound at or below this (m) is left to FCL's collision test: far above rounding and FCL's
// tolerances (~1e-6 m), so a pair whose bound is above it is free for that test too.
constexpr double kBoundMargin = 1e-3;

}  // namespace

MotionCheckResult CollisionWorld::exhaustive_motion(const ArmState& from, const Joints& dq,
                                                    const ArmState& to, int steps,
                                                    const CollisionRequest& request) {
  MotionCheckResult result;
  for (int k = 1; k <= steps; ++k) {
    const CollisionResult c = collide(motion_sample(from, dq, to, k, steps), request);
    ++result.samples;
    if (c.in_collision) return collided(result, c, k, steps);
  }
  return result;
}

MotionCheckResult CollisionWorld::bounded_motion(const ArmState& from, const Joints& dq,
                                                 const ArmState& to, int steps,
                                                 const CollisionRequest& request) {
  const CollisionModel& m = *model_;
  const auto& pairs = m.pairs().pairs();
  const PairLevers& levers = m.pairs().levers();
  const auto requested = [&](std::size_t p) {
    const TrackedPair& t = pairs[p];
    return !skipped(m.arm(), request, {BodyRef::Kind::kArm, t.arm}, objects_->tag_of(t));
  };
  bounds_.advance_to(from, levers);
  // The whole motion at once: when no requested pair can close to contact over it, no sample
  // can collide.
  bounds_.measure(to, levers);
  bool clear = true;
  for (std::size_t p = 0; p < pairs.size() && clear; ++p) {
    clear = !(bounds_.lower(p) - bounds_.closing()[static_cast<Eigen::Index>(p)] <= kBoundMargin) ||
            !requested(p);
  }
  MotionCheckResult result;
  if (clear) {
    bounds_.commit(to);
    state_ = to;
    synced_ = false;
    result.samples = steps;
    return result;
  }
  for (int k = 1; k <= steps; ++k) {
    const ArmState s = motion_sample(from, dq, to, k, steps);
    bounds_.advance_to(s, levers);
    state_ = s;
    synced_ = false;
    ++result.samples;
    bool near = false;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      if (bounds_.lower(p) > kBoundMargin || !requested(p)) continue;
      sync();
      bounds_.set(p, pair_lower_bound(p));
      near = near || !(bounds_.lower(p) > kBoundMargin);
    }
    if (!near) continue;
    // A pair at contact distance: the broadphase decides, as the exhaustive check does.
    const CollisionResult c = collide(request);
    if (c.in_collision) return collided(result, c, k, steps);
  }
  return result;
}

double CollisionWorld::pair_lower_bound(std::size_t p) const {
  const TrackedPair& t = model_->pairs().pairs()[p];
  const CollisionModel::Geometry& g = model_->geometry();
  const auto arm = static_cast<std::size_t>(t.arm);
  const auto other = static_cast<std::size_t>(t.other);
  // FCL's GJK distance can be centimetres too large (box against box) but its nearest points
  // still point the right way: the bound is the bodies' separation along that direction (and
  // a few others), exact for the true direction and never more than the distance.
  fcl::DistanceRequestd request(true);
  request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: no per-call allocation
  fcl::DistanceResultd result;
  fcl::CollisionObjectd* a = objects_->arm[arm].get();
  fcl::CollisionObjectd* b = (t.self ? objects_->arm : objects_->scene)[other].get();
  fcl::distance(a, b, request, result);
  ConvexBody body_a = g.arm_convex[arm];
  body_a.pose = poses_[arm];
  ConvexBody body_b = t.self ? g.arm_convex[other] : g.scene_convex[other];
  if (t.self) body_b.pose = poses_[other];
  return separation_lower_bound(body_a, body_b,
                                result.nearest_points[1] - result.nearest_points[0]);
}

std::optional<CollisionEvent> CollisionWorld::check_tick(const ArmState& from, const ArmState& to,
                                                         std::int64_t tick,
                                                         const MotionCheckOptions& options) {
  const MotionCheckResult m = check_motion(from, to, options);
  if (!m.in_collision) return std::nullopt;
  return CollisionEvent{tick, m.pair};
}

}  // namespace telos::models
