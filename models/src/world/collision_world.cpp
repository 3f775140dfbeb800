#include "telos/models/world/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/world/collision_module.hpp"

namespace telos::models {

namespace {

static_assert(kArmBodyCount <= 16, "one bit per arm body in CollisionWorld::posed_");

const CollisionNarrowphase& narrowphase() { return CollisionModule::narrowphase(); }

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

// The axis-aligned box of `b`: its centre ± its extent along each base axis.
BodyBox box_of(const ConvexBody& b) {
  const Mat3& r = b.pose.linear();
  Vec3 half;
  if (b.kind == ShapeKind::kBox) {
    half = r.cwiseAbs() * b.half;
  } else {
    const Vec3 z = r.col(2);
    for (int i = 0; i < 3; ++i) {
      const double across = b.kind == ShapeKind::kCylinder
                                ? b.radius * std::sqrt(std::max(0.0, 1.0 - z[i] * z[i]))
                                : b.radius;
      half[i] = b.half_length * std::abs(z[i]) + across;
    }
  }
  return {b.pose.translation() - half, b.pose.translation() + half};
}

// The gap between two boxes: a lower bound on the distance of what they hold (−∞ never; 0 or
// less when they overlap).
double gap(const BodyBox& a, const BodyBox& b) {
  return ((a.lo - b.hi).cwiseMax(b.lo - a.hi)).maxCoeff();
}

// Which pairs a query looks at. The base stands on the table, so that pair never counts.
bool skipped(const MicoLinkShapes& arm, const CollisionRequest& request, BodyRef a, BodyRef b) {
  if (b.kind == BodyRef::Kind::kArm) return !request.self || arm.adjacent(a.index, b.index);
  if (!request.scene) return true;
  if (b.kind == BodyRef::Kind::kTable) return a.index == MicoLinkShapes::kBase;
  return request.ignore_object && static_cast<std::size_t>(b.index) == *request.ignore_object;
}

// The order in which colliding pairs are reported (`CollisionResult::pair`): a scene pair before
// a self pair; the arm body farthest out first (for a self pair its outer body, then its inner
// one, farther out first), then the table before the objects, objects by index.
bool reported_before(BodyRef a, BodyRef b, BodyRef other_a, BodyRef other_b) {
  const bool self = b.kind == BodyRef::Kind::kArm;
  const bool other_self = other_b.kind == BodyRef::Kind::kArm;
  if (self != other_self) return !self;
  const int outer = self ? b.index : a.index;
  const int other_outer = self ? other_b.index : other_a.index;
  if (outer != other_outer) return outer > other_outer;
  if (self) return a.index > other_a.index;
  if (b.kind != other_b.kind) return b.kind < other_b.kind;
  return b.index < other_b.index;
}

}  // namespace

CollisionModel::CollisionModel(Scene scene)
    : scene_(std::move(scene)), pairs_(arm_, scene_.table().has_value(), scene_.objects().size()) {
  for (int i = 0; i < kArmBodyCount; ++i) {
    const LinkShape& s = arm_.shapes()[static_cast<std::size_t>(i)];
    arm_bodies_[static_cast<std::size_t>(i)] =
        convex(s.kind, s.radius, s.length, s.box_size, Eigen::Isometry3d::Identity());
  }
  const auto add = [&](const SceneObject& o) {
    scene_bodies_.push_back(convex(o.kind, o.radius, o.height, o.size, to_isometry(o.pose)));
    scene_boxes_.push_back(box_of(scene_bodies_.back()));
  };
  if (scene_.table()) add(*scene_.table());
  for (const SceneObject& o : scene_.objects()) add(o);
  report_order_.resize(pairs_.size());
  for (std::size_t p = 0; p < pairs_.size(); ++p) report_order_[p] = p;
  const auto& pairs = pairs_.pairs();
  std::stable_sort(report_order_.begin(), report_order_.end(), [&](std::size_t x, std::size_t y) {
    const BodyRef xa{BodyRef::Kind::kArm, pairs[x].arm};
    const BodyRef ya{BodyRef::Kind::kArm, pairs[y].arm};
    return reported_before(xa, other(pairs[x]), ya, other(pairs[y]));
  });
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

BodyRef CollisionModel::other(const TrackedPair& pair) const {
  if (pair.self) return {BodyRef::Kind::kArm, pair.other};
  if (scene_.table()) {
    return pair.other == 0 ? BodyRef{BodyRef::Kind::kTable, 0}
                           : BodyRef{BodyRef::Kind::kObject, pair.other - 1};
  }
  return {BodyRef::Kind::kObject, pair.other};
}

CollisionWorld::CollisionWorld(std::shared_ptr<const CollisionModel> model)
    : model_(std::move(model)) {
  TELOS_CHECK(model_ != nullptr, "collision world needs a model");
  bodies_ = model_->arm_bodies();
  bounds_ = CollisionBounds(model_->pairs());
  hints_.assign(model_->pairs().size(), PairHint{});
  set_state(ArmState{});
}

CollisionWorld::CollisionWorld(Scene scene)
    : CollisionWorld(CollisionModel::make(std::move(scene))) {}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(const CollisionWorld& other) = default;
CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) = default;
CollisionWorld::CollisionWorld(CollisionWorld&& other) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&& other) noexcept = default;

void CollisionWorld::set_state(const ArmState& state) {
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  move_to(state, nullptr);
  sync();
}

void CollisionWorld::set_state(const ArmState& state, const LinkFrames& frames) {
  TELOS_CHECK(state.q.allFinite() && std::isfinite(state.gripper), "arm state must be finite");
  move_to(state, &frames);
  sync();
}

void CollisionWorld::move_to(const ArmState& state, const LinkFrames* frames) {
  state_ = state;
  posed_ = 0;
  boxed_ = 0;
  frames_synced_ = frames != nullptr;
  if (frames != nullptr) frames_ = *frames;
}

void CollisionWorld::sync() const {
  for (int i = 0; i < kArmBodyCount; ++i) {
    sync_body(i);
    const auto bit = static_cast<std::uint16_t>(1u << i);
    if ((boxed_ & bit) != 0) continue;
    boxes_[static_cast<std::size_t>(i)] = box_of(bodies_[static_cast<std::size_t>(i)]);
    boxed_ = static_cast<std::uint16_t>(boxed_ | bit);
  }
}

void CollisionWorld::sync_body(int body) const {
  const auto bit = static_cast<std::uint16_t>(1u << body);
  if ((posed_ & bit) != 0) return;
  if (!frames_synced_) model_->kinematics().link_frames(state_.q, &frames_);
  frames_synced_ = true;
  const auto i = static_cast<std::size_t>(body);
  poses_[i] = model_->arm().pose(frames_, state_.gripper, body);
  bodies_[i].pose = poses_[i];
  posed_ = static_cast<std::uint16_t>(posed_ | bit);
}

void CollisionWorld::sync_pair(std::size_t p) const {
  const TrackedPair& t = model_->pairs().pairs()[p];
  sync_body(t.arm);
  if (t.self) sync_body(t.other);
}

BodyPair CollisionWorld::make_pair(BodyRef a, BodyRef b) const {
  return {a, b, model_->name(a), model_->name(b)};
}

bool CollisionWorld::requested(const CollisionRequest& request, std::size_t p) const {
  const TrackedPair& t = model_->pairs().pairs()[p];
  return !skipped(model_->arm(), request, {BodyRef::Kind::kArm, t.arm}, model_->other(t));
}

const ConvexBody& CollisionWorld::far_body(const TrackedPair& t) const {
  const auto other = static_cast<std::size_t>(t.other);
  return t.self ? bodies_[other] : model_->scene_bodies()[other];
}

double CollisionWorld::box_gap(std::size_t p) const {
  const TrackedPair& t = model_->pairs().pairs()[p];
  const auto other = static_cast<std::size_t>(t.other);
  return gap(boxes_[static_cast<std::size_t>(t.arm)],
             t.self ? boxes_[other] : model_->scene_boxes()[other]);
}

bool CollisionWorld::pair_collides(std::size_t p) const {
  sync_pair(p);
  const TrackedPair& t = model_->pairs().pairs()[p];
  return narrowphase().collide(bodies_[static_cast<std::size_t>(t.arm)], far_body(t));
}

CollisionResult CollisionWorld::collide(const CollisionRequest& request) const {
  sync();
  const auto& pairs = model_->pairs().pairs();
  for (const std::size_t p : model_->report_order()) {
    if (!requested(request, p) || provably_apart(box_gap(p))) continue;
    const TrackedPair& t = pairs[p];
    const ConvexBody& a = bodies_[static_cast<std::size_t>(t.arm)];
    if (provably_apart(separation_lower_bound(a, far_body(t), Vec3::Zero()))) continue;
    if (!pair_collides(p)) continue;
    return {true, make_pair({BodyRef::Kind::kArm, t.arm}, model_->other(t))};
  }
  return {};
}

CollisionResult CollisionWorld::collide(const ArmState& state, const CollisionRequest& request) {
  set_state(state);
  return collide(request);
}

DistanceResult CollisionWorld::distance(const CollisionRequest& request) const {
  sync();
  const auto& pairs = model_->pairs().pairs();
  double best = std::numeric_limits<double>::infinity();
  std::size_t closest = pairs.size();
  NarrowphaseDistance nearest;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (!requested(request, p) || !(box_gap(p) < best)) continue;
    const TrackedPair& t = pairs[p];
    const NarrowphaseDistance d =
        narrowphase().distance(bodies_[static_cast<std::size_t>(t.arm)], far_body(t));
    if (d.distance < best) {
      best = d.distance;
      closest = p;
      nearest = d;
    }
  }
  DistanceResult result;
  const CollisionResult hit = collide(request);
  result.in_collision = hit.in_collision;
  const auto closest_pair = [&] {
    const TrackedPair& t = pairs[closest];
    return make_pair({BodyRef::Kind::kArm, t.arm}, model_->other(t));
  };
  if (hit.in_collision) {
    // FCL's distance and collision tests can disagree at contact; the collision test decides.
    if (best < 0.0) {
      result.distance = best;
      result.pair = closest_pair();
    } else {
      result.distance = -1e-9;
      result.pair = hit.pair;
    }
    return result;
  }
  if (closest == pairs.size()) return result;
  result.distance = std::max(best, 0.0);
  result.pair = closest_pair();
  result.point_a = nearest.point_a;
  result.point_b = nearest.point_b;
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
             : bounded_motion(from, dq, to, steps, options.request, options.to_frames);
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
                                                 const CollisionRequest& request,
                                                 const LinkFrames* end_frames) {
  const CollisionModel& m = *model_;
  const auto& pairs = m.pairs().pairs();
  watch(request);
  bounds_.advance_to(from);
  // The whole motion at once: when no requested pair can close to contact over it, no sample
  // can collide.
  bounds_.measure(to);
  MotionCheckResult result;
  if (provably_apart(bounds_.least_after_closing())) {
    bounds_.commit(to);
    move_to(to, end_frames);
    result.samples = steps;
    return result;
  }
  // The samples split the segment just measured into `steps` equal parts (the same |Δq_j| and
  // |Δc| each), so each part closes every pair by a `steps`-th of the whole.
  bounds_.split_closing(steps);
  ++motion_;
  for (int k = 1; k <= steps; ++k) {
    const ArmState s = motion_sample(from, dq, to, k, steps);
    bounds_.commit(s);
    move_to(s, k == steps ? end_frames : nullptr);
    ++result.samples;
    bool near = false;
    for (const std::size_t p : bounds_.pairs_within(kApartMargin)) {
      // The distance at this sample is at least the pair's distance at the motion's end less
      // what it can close over the samples left: when that shows it apart, no exact query here.
      if (end_frames != nullptr && end_shows_apart(p, to, *end_frames, steps - k)) {
        if (k == steps) bounds_.set(p, hints_[p].end_bound);
        continue;
      }
      sync_pair(p);
      bounds_.set(p, pair_lower_bound(p));
      near = near || !provably_apart(bounds_.lower(p));
    }
    if (!near) continue;
    // FCL's collision test of every pair still within the margin, in the order `collide` asks
    // it: the pairs it skips are provably apart, so the first colliding pair is `collide`'s.
    for (const std::size_t p : m.report_order()) {
      if (provably_apart(bounds_.lower(p)) || !bounds_.watched(p)) continue;
      hints_[p].touching = pair_collides(p);
      if (!hints_[p].touching) continue;
      const TrackedPair& t = pairs[p];
      CollisionResult c{true, make_pair({BodyRef::Kind::kArm, t.arm}, m.other(t))};
      return collided(result, c, k, steps);
    }
  }
  return result;
}

bool CollisionWorld::end_shows_apart(std::size_t p, const ArmState& to, const LinkFrames& frames,
                                     int parts_left) {
  PairHint& hint = hints_[p];
  if (hint.end_motion != motion_) {
    // The pair's bodies at the motion's end, from its link frames: separating axes only (the
    // axis of the pair's last bound first), no FCL.
    const TrackedPair& t = model_->pairs().pairs()[p];
    const MicoLinkShapes& arm = model_->arm();
    ConvexBody a = model_->arm_bodies()[static_cast<std::size_t>(t.arm)];
    a.pose = arm.pose(frames, to.gripper, t.arm);
    ConvexBody b;
    if (t.self) {
      b = model_->arm_bodies()[static_cast<std::size_t>(t.other)];
      b.pose = arm.pose(frames, to.gripper, t.other);
    }
    const ConvexBody& far = t.self ? b : model_->scene_bodies()[static_cast<std::size_t>(t.other)];
    hint.end_bound = separation_along(a, far, hint.axis);
    if (!provably_apart(hint.end_bound)) {
      hint.end_bound = separation_lower_bound(a, far, hint.axis, &hint.axis);
    }
    hint.end_motion = motion_;
  }
  const double part = bounds_.closing()[static_cast<Eigen::Index>(model_->pairs().clock_of(p))];
  return provably_apart(hint.end_bound - parts_left * part);
}

void CollisionWorld::watch(const CollisionRequest& request) {
  if (watching_ && *watching_ == request) return;
  for (std::size_t p = 0; p < bounds_.size(); ++p) bounds_.watch(p, requested(request, p));
  watching_ = request;
}

double CollisionWorld::pair_lower_bound(std::size_t p) {
  const TrackedPair& t = model_->pairs().pairs()[p];
  const ConvexBody& a = bodies_[static_cast<std::size_t>(t.arm)];
  const ConvexBody& b = far_body(t);
  // Certificates without FCL first: the bodies' separation along the axis that gave the pair's
  // last bound alone, then along every axis `separation_lower_bound` tries. While the pair is
  // more than the margin apart that is all a tick pays; FCL is asked only when neither can show
  // it, so no answer changes, and the axis kept from before changes only the cost.
  Vec3& direction = hints_[p].axis;
  const double along = separation_along(a, b, direction);
  if (provably_apart(along)) return along;
  const double quick = separation_lower_bound(a, b, direction, &direction);
  // A pair FCL found touching last time and no axis shows apart now is most likely touching
  // still: FCL's collision test decides it without a distance query first.
  if (provably_apart(quick) || hints_[p].touching) return quick;
  // FCL's GJK distance can be centimetres too large (box against box) but its nearest points
  // still point the right way: the bound is the bodies' separation along that direction (and
  // a few others), exact for the true direction and never more than the distance.
  const NarrowphaseDistance d = narrowphase().separation_hint(a, b);
  direction = d.point_b - d.point_a;
  return separation_lower_bound(a, b, direction, &direction);
}

std::optional<CollisionEvent> CollisionWorld::check_tick(const ArmState& from, const ArmState& to,
                                                         std::int64_t tick,
                                                         const MotionCheckOptions& options) {
  const MotionCheckResult m = check_motion(from, to, options);
  if (!m.in_collision) return std::nullopt;
  return CollisionEvent{tick, m.pair};
}

}  // namespace telos::models
