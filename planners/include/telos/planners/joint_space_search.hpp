#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "telos/core/eigen.hpp"

namespace telos::planners {

/// The joint-space search of a reference plan (a sampling-based planner and its path
/// simplification), behind an interface so that the planning library it runs on (OMPL) is loaded
/// only when a plan is actually computed (`planner_module.hpp`). Everything here is header-only
/// and plain data or pure virtual, so the module that implements it links no telos code.
///
/// Search coordinates: the continuous joints j1, j4, j5, j6 in [−π, π) (the search's SO(2)
/// angles), j2 and j3 (rad) as they are. The caller converts from and to telos' [0, 2π).

/// One state sampler's draws, in search coordinates. The search allocates samplers in a fixed
/// order on one thread; each draws from its own random stream.
class JointSearchSampler {
 public:
  virtual ~JointSearchSampler() = default;
  /// A configuration uniform over the joint space.
  virtual Joints uniform() = 0;
  /// A configuration within `distance` (rad, per joint) of `near`.
  virtual Joints uniform_near(const Joints& near, double distance) = 0;
  /// A configuration normally distributed (sd `stddev`, rad) about `mean`.
  virtual Joints gaussian(const Joints& mean, double stddev) = 0;
};

/// A straight joint-space motion's check that also says how far it is free.
struct JointMotionCheck {
  bool free = true;
  /// When not free: the fraction of the motion at its last free check (in [0, 1)).
  double last_free_fraction = 0.0;
};

/// What the search asks of the scene: state and motion validity, and samplers.
class JointSearchWorld {
 public:
  virtual ~JointSearchWorld() = default;
  /// Whether `q` is within the joint limits and collision-free.
  virtual bool valid(const Joints& q) = 0;
  /// Whether `to` is within the joint limits and the straight motion from `from` is free.
  virtual bool motion_free(const Joints& from, const Joints& to) = 0;
  /// The straight motion from `from` to `to`: free, or up to which fraction it is free.
  virtual JointMotionCheck check_motion(const Joints& from, const Joints& to) = 0;
  /// The next sampler (the search's samplers draw from streams handed out in order).
  virtual std::unique_ptr<JointSearchSampler> make_sampler() = 0;
};

/// A joint-space search problem, in search coordinates.
struct JointSearchProblem {
  Joints start = Joints::Zero();
  Joints goal = Joints::Zero();
  /// Bounds (rad) of the joints that are not continuous (j2, j3); ignored for the others.
  std::array<double, 6> lower{};
  std::array<double, 6> upper{};
  /// "RRTConnect", "RRT", "RRTstar", "BiEST" or "LazyPRM" (checked by the caller).
  std::string planner = "RRTConnect";
  std::uint32_t max_iterations = 20000;  ///< termination-condition evaluations before it stops
  double time_budget_s = 0.0;            ///< wall-clock budget on top; 0 = none
  bool simplify = true;                  ///< shortcut the path found
  std::uint32_t planner_seed = 0;        ///< the planner's own generator
  std::uint32_t simplifier_seed = 0;     ///< the simplifier's own generator
};

/// How a search ended.
enum class JointSearchOutcome : std::uint8_t {
  kExact,        ///< the path ends at the goal
  kApproximate,  ///< the path ends at the closest state reached
  kNoPath,       ///< nothing found within the iterations
};

/// A search's result: the path's states in search coordinates (empty for kNoPath).
struct JointSearchResult {
  JointSearchOutcome outcome = JointSearchOutcome::kNoPath;
  std::vector<Joints> path;
  std::uint32_t iterations = 0;  ///< termination-condition evaluations used (<= the limit)
};

/// The search. Immutable; `search` may run concurrently on many threads (one world each).
class JointSpaceSearch {
 public:
  virtual ~JointSpaceSearch() = default;
  /// Searches `problem` in `world`. A plan's random numbers all come from `world`'s samplers and
  /// the problem's seeds, so the result is a function of its inputs alone.
  [[nodiscard]] virtual JointSearchResult search(const JointSearchProblem& problem,
                                                 JointSearchWorld* world) const = 0;
};

/// The entry point a planner module exports (C linkage): its search, alive for the process.
/// The `_v1` names this interface's layout; a changed interface gets a new name, so a module of
/// another build fails to load with a clear message instead of misbehaving.
inline constexpr const char* kPlannerModuleEntryPoint = "telos_joint_space_search_v1";
using PlannerModuleEntryPoint = const JointSpaceSearch* (*)();

}  // namespace telos::planners
