#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/robot/mico_link_shapes.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_bounds.hpp"
#include "telos/models/world/scene.hpp"

namespace telos::models {

/// One body of a collision world: an arm body (`MicoLinkShapes` index), the table, or a scene
/// object (index into `Scene::objects()`).
struct BodyRef {
  enum class Kind : std::uint8_t { kNone, kArm, kTable, kObject };
  Kind kind = Kind::kNone;
  int index = -1;

  friend bool operator==(const BodyRef&, const BodyRef&) = default;
};

/// Two bodies, with their names (views into the model, valid while it lives).
struct BodyPair {
  BodyRef a;  ///< always an arm body when set
  BodyRef b;  ///< another arm body (self-collision) or a scene body
  std::string_view name_a;
  std::string_view name_b;
};

/// What a collision query looks at.
struct CollisionRequest {
  bool scene = true;  ///< arm against the table and the objects
  bool self = true;   ///< arm against itself (non-adjacent bodies only)
  /// A scene object left out (e.g. the one being grasped), by index into `Scene::objects()`.
  std::optional<std::size_t> ignore_object;

  friend bool operator==(const CollisionRequest&, const CollisionRequest&) = default;
};

/// The answer of `CollisionWorld::collide`.
struct CollisionResult {
  bool in_collision = false;
  /// When in collision, the colliding pair reported: a pair with the scene when there is one
  /// (else a self pair); among those, the arm body farthest out the chain (a self pair by its
  /// outer body, then its inner one), then the table before the objects, objects by index. A
  /// function of the configuration alone.
  BodyPair pair;
};

/// The answer of `CollisionWorld::distance`. `distance >= 0` exactly when there is no collision.
struct DistanceResult {
  /// Smallest distance over the pairs requested (m); +inf when nothing was checked. When in
  /// collision it is negative: FCL's penetration depth where it computes one, else −1e−9.
  double distance = std::numeric_limits<double>::infinity();
  bool in_collision = false;
  BodyPair pair;                ///< the closest (or a colliding) pair
  Vec3 point_a = Vec3::Zero();  ///< nearest point on `pair.a` (base frame, m), when not colliding
  Vec3 point_b = Vec3::Zero();  ///< nearest point on `pair.b`
};

/// How `CollisionWorld::check_motion` decides its samples. Both give the same answer for every
/// motion by construction (each asks FCL's collision test about the same pairs that are not
/// `provably_apart`, in the same order; a property test runs them side by side); they differ
/// only in cost.
enum class MotionCheckMethod : std::uint8_t {
  /// Conservative advancement: the world keeps, per pair of bodies, a lower bound on their
  /// distance from its last exact query, lowered by the most the pair can close over each motion
  /// (`BodyMotionRadii`); FCL's distance query is asked only about pairs whose bound can reach
  /// the margin, and its collision test only about pairs still within it. Cheap for a sequence
  /// of short motions, as the ticks of a trial.
  kBounded,
  /// Every sample through `CollisionWorld::collide`. Cheaper for unrelated queries (motion
  /// planning), where no bound from the last query helps.
  kExhaustive,
};

/// Options of `CollisionWorld::check_motion`.
struct MotionCheckOptions {
  /// Largest displacement (m) of any arm point between two checked samples, bounded with
  /// `MicoLinkShapes::sweep_radius`. 5 mm cannot step a link through a 2 cm object.
  double resolution_m = 0.005;
  CollisionRequest request;
  MotionCheckMethod method = MotionCheckMethod::kBounded;
  /// The link frames of the motion's end, `MicoKinematics::link_frames(to.q)`, when the caller
  /// has computed them (e.g. for its own use of `to`): a bounded check then takes them instead of
  /// computing them again. Null: the check computes what it needs. Must outlive the call.
  const LinkFrames* to_frames = nullptr;
};

/// The answer of `CollisionWorld::check_motion`.
struct MotionCheckResult {
  bool in_collision = false;
  double fraction = 1.0;  ///< the first colliding sample's fraction of the motion (1 when free)
  BodyPair pair;          ///< the colliding pair
  int samples = 0;        ///< configurations checked
};

/// A tick whose motion was rejected because it would have collided.
struct CollisionEvent {
  std::int64_t tick = 0;
  BodyPair pair;
};

/// An axis-aligned box (base frame, m) holding a body.
struct BodyBox {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
};

/// The margin (m) of `provably_apart`.
inline constexpr double kApartMargin = 1e-3;

/// Whether a pair whose distance is bounded below by `bound` (m) is provably apart for FCL's
/// collision test. The margin, 1 mm, is a thousand times FCL's own contact tolerance (its GJK
/// and EPA tolerances, 1e−6 m) and far above the rounding of the bounds, so a pair skipped here
/// is one FCL's test would find free: skipping it changes no verdict.
[[nodiscard]] inline bool provably_apart(double bound) { return bound > kApartMargin; }

/// The immutable part of a collision world: the scene, the arm's shapes, the bodies as the
/// narrowphase and the distance bounds see them, and the order in which colliding pairs are
/// reported. Built once per scene and shared (`shared_ptr<const CollisionModel>`) by every
/// `CollisionWorld`, on any number of threads. Building one needs no FCL.
class CollisionModel {
 public:
  /// The bodies and pairs of `scene` and of the MICO.
  explicit CollisionModel(Scene scene);
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  /// `std::make_shared<const CollisionModel>(scene)`.
  [[nodiscard]] static std::shared_ptr<const CollisionModel> make(Scene scene);

  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const MicoLinkShapes& arm() const { return arm_; }
  [[nodiscard]] const MicoKinematics& kinematics() const { return kinematics_; }
  /// The name of a body ("" for kNone).
  [[nodiscard]] std::string_view name(BodyRef body) const;

  /// Every pair of bodies a query can look at (arm–scene and non-adjacent arm–arm, the base–
  /// table pair excepted), in a fixed order, with how fast each can close.
  [[nodiscard]] const CollisionPairs& pairs() const { return pairs_; }
  /// The pairs (indices into `pairs()`) in the order `CollisionResult::pair` chooses among
  /// colliding ones: the scene pairs, then the self pairs, each by that rule.
  [[nodiscard]] const std::vector<std::size_t>& report_order() const { return report_order_; }
  /// The arm's bodies in their local frames (pose identity), by `MicoLinkShapes` index.
  [[nodiscard]] const std::array<ConvexBody, kArmBodyCount>& arm_bodies() const {
    return arm_bodies_;
  }
  /// The scene's bodies at their poses, by scene slot (the table first when there is one).
  [[nodiscard]] const std::vector<ConvexBody>& scene_bodies() const { return scene_bodies_; }
  /// Their axis-aligned boxes, by scene slot.
  [[nodiscard]] const std::vector<BodyBox>& scene_boxes() const { return scene_boxes_; }
  /// The body on the far side of `pair` (an arm body, the table or an object).
  [[nodiscard]] BodyRef other(const TrackedPair& pair) const;

 private:
  Scene scene_;
  MicoLinkShapes arm_;
  MicoKinematics kinematics_;
  CollisionPairs pairs_;
  std::vector<std::size_t> report_order_;
  std::array<ConvexBody, kArmBodyCount> arm_bodies_;
  std::vector<ConvexBody> scene_bodies_;
  std::vector<BodyBox> scene_boxes_;
};

/// The arm in its scene, for collision and distance queries at a configuration. It holds the arm
/// bodies' poses for its state and the `CollisionBounds` of its bounded motion checks (per-world
/// data); the exact tests go through `CollisionNarrowphase`, one pair at a time.
///
/// Every verdict is a function of the configuration alone: a query decides each pair on its own,
/// in the fixed order of `CollisionModel::report_order()`, with the arm body as FCL's first
/// argument and a fixed request, and skips a pair only when a conservative lower bound on its
/// distance (its bodies' axis-aligned boxes, `separation_lower_bound`, or the world's
/// `CollisionBounds`) shows it `provably_apart`. No broadphase tree, no cached solver state: what
/// the world was asked before changes which pairs are skipped, never an answer.
///
/// Threads: a world is mutable (its arm poses) and must be used by one thread at a time; make
/// one per trial or thread. Copying is cheap (no allocation beyond the bounds and the pairs'
/// hints) and gives an independent world over the same shared model.
class CollisionWorld {
 public:
  /// A world over `model`, with the arm at q = 0, gripper open. @pre `model` is not null.
  explicit CollisionWorld(std::shared_ptr<const CollisionModel> model);
  /// A world over a new model of `scene`.
  explicit CollisionWorld(Scene scene);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld& other);
  CollisionWorld(CollisionWorld&& other) noexcept;
  CollisionWorld& operator=(CollisionWorld&& other) noexcept;

  [[nodiscard]] const CollisionModel& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const CollisionModel>& shared_model() const { return model_; }

  /// Moves the arm bodies to `state` (forward kinematics, then pose updates).
  /// @pre `state` is finite (aborts otherwise).
  void set_state(const ArmState& state);
  /// `set_state(state)` with the link frames of `state.q` already computed
  /// (`MicoKinematics::link_frames`), which it takes instead of computing them again.
  /// @pre `state` is finite (aborts otherwise); `frames` are those of `state.q`.
  void set_state(const ArmState& state, const LinkFrames& frames);
  /// The arm state the bodies are at.
  [[nodiscard]] const ArmState& state() const { return state_; }
  /// The arm bodies' poses for the current state.
  [[nodiscard]] const ArmBodyPoses& body_poses() const {
    sync();
    return poses_;
  }
  /// The distance bounds of bounded motion checks (for tests and diagnostics).
  [[nodiscard]] const CollisionBounds& bounds() const { return bounds_; }

  /// Whether the arm, at its current state, collides, and the pair reported (`CollisionResult`).
  [[nodiscard]] CollisionResult collide(const CollisionRequest& request = {}) const;
  /// `set_state(state)`, then `collide(request)`.
  [[nodiscard]] CollisionResult collide(const ArmState& state,
                                        const CollisionRequest& request = {});

  /// The minimum distance over the requested pairs at the current state, with the pair named:
  /// FCL's distance query of each pair in the order of `CollisionModel::pairs()`, skipping a pair
  /// whose boxes are already at least the best distance apart; the first of equal pairs wins. The
  /// collision verdict is `collide`'s.
  [[nodiscard]] DistanceResult distance(const CollisionRequest& request = {}) const;
  /// `set_state(state)`, then `distance(request)`.
  [[nodiscard]] DistanceResult distance(const ArmState& state,
                                        const CollisionRequest& request = {});

  /// Checks the straight joint-space motion `from` → `to` (continuous joints the short way, the
  /// gripper linearly) at samples no more than `options.resolution_m` apart for any arm point,
  /// excluding `from` itself: the first sample in collision and its pair are those of `collide`
  /// at each sample, whichever `options.method` decides them. Leaves the world
  /// at the last sample checked. Allocation-free for a collision-free motion.
  [[nodiscard]] MotionCheckResult check_motion(const ArmState& from, const ArmState& to,
                                               const MotionCheckOptions& options = {});

  /// One tick of simulation: checks the motion `from` → `to` and returns the collision event if
  /// it collides (the simulation then keeps `from`: the tick's motion is rejected).
  [[nodiscard]] std::optional<CollisionEvent> check_tick(const ArmState& from, const ArmState& to,
                                                         std::int64_t tick,
                                                         const MotionCheckOptions& options = {});

 private:
  BodyPair make_pair(BodyRef a, BodyRef b) const;
  // Sets `state_` (with its link frames when given) and leaves the poses to `sync`.
  void move_to(const ArmState& state, const LinkFrames* frames);
  // Brings the poses and the boxes to `state_` when a bounded check moved it without them.
  void sync() const;
  // Brings one body's pose to `state_`, the link frames first if need be.
  void sync_body(int body) const;
  // Brings the arm bodies of pair `p` to `state_`.
  void sync_pair(std::size_t p) const;
  [[nodiscard]] bool requested(const CollisionRequest& request, std::size_t p) const;
  // The pair's second body at the synced state.
  [[nodiscard]] const ConvexBody& far_body(const TrackedPair& t) const;
  // A lower bound (m) on pair `p`'s distance from the bodies' boxes alone.
  [[nodiscard]] double box_gap(std::size_t p) const;
  // FCL's collision test of pair `p` at the synced state.
  [[nodiscard]] bool pair_collides(std::size_t p) const;
  [[nodiscard]] MotionCheckResult exhaustive_motion(const ArmState& from, const Joints& dq,
                                                    const ArmState& to, int steps,
                                                    const CollisionRequest& request);
  [[nodiscard]] MotionCheckResult bounded_motion(const ArmState& from, const Joints& dq,
                                                 const ArmState& to, int steps,
                                                 const CollisionRequest& request,
                                                 const LinkFrames* end_frames);
  // Whether pair `p`'s distance at the end of the current bounded motion (`to`, with link
  // frames `frames`), less what it can close over `parts_left` parts of it, shows it apart; the
  // bound at the end is worked out once per motion (`PairHint::end_bound`).
  [[nodiscard]] bool end_shows_apart(std::size_t p, const ArmState& to, const LinkFrames& frames,
                                     int parts_left);
  // Makes the bounds watch exactly the pairs `request` looks at (a pass over the pairs only when
  // the request changed).
  void watch(const CollisionRequest& request);
  // A lower bound on the distance of pair `p` of the model's pairs at the synced state (m): its
  // separation along the pair's last direction, else along an FCL distance query's direction.
  [[nodiscard]] double pair_lower_bound(std::size_t p);

  std::shared_ptr<const CollisionModel> model_;
  ArmState state_;
  // Poses of `state_`, brought up to date lazily (one thread at a time, as the whole world).
  mutable LinkFrames frames_;
  mutable ArmBodyPoses poses_;
  mutable std::array<ConvexBody, kArmBodyCount> bodies_;
  mutable std::array<BodyBox, kArmBodyCount> boxes_;
  mutable bool frames_synced_ = false;  // `frames_` are those of `state_` (the poses may not be)
  // Bit i set: body i's pose and body are those of `state_`.
  mutable std::uint16_t posed_ = 0;
  // Bit i set: body i's box is that of `state_` (the queries that read boxes set them).
  mutable std::uint16_t boxed_ = 0;
  CollisionBounds bounds_;
  // The request `bounds_` watches the pairs of (none yet when empty).
  std::optional<CollisionRequest> watching_;
  // Per pair, what a bounded check learnt of it (`pair_lower_bound`): hints only, which change
  // which pairs need FCL and which FCL query, never an answer.
  struct PairHint {
    // The axis that gave its last bound (zero before the first): the first axis a new bound
    // tries.
    Vec3 axis = Vec3::Zero();
    // FCL's collision test found it touching the last time a bounded check asked: a pair pushed
    // against something stays so from tick to tick, and FCL's distance query would give no
    // certificate.
    bool touching = false;
    // A lower bound (m) on its distance at the end of the bounded motion numbered `end_motion`.
    double end_bound = 0.0;
    std::uint64_t end_motion = 0;
  };
  std::vector<PairHint> hints_;
  // The number of bounded motions that needed samples, which `PairHint::end_motion` names.
  std::uint64_t motion_ = 0;
};

}  // namespace telos::models
