// The planner module (telos_ompl_planner.so): the joint-space search of reference plans on OMPL.
// The planners library loads it with dlopen the first time a plan is computed (a plan-cache
// miss), so a process whose plans are all cached never maps OMPL, ODE or the Boost libraries
// OMPL needs. It links no telos code: the scene, the samplers and the coordinate conversions stay
// in the program, behind `JointSearchWorld`.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <limits>
#include <memory>

#include "telos/planners/joint_space_search.hpp"

namespace telos::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// j1, j4, j5, j6 are SO(2) subspaces; j2, j3 bounded reals (the MICO's joint layout).
constexpr std::array<bool, 6> kContinuous = {true, false, false, true, true, true};

void to_ompl(const Joints& q, ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  for (unsigned int i = 0; i < 6; ++i) {
    if (kContinuous[i]) {
      c->as<ob::SO2StateSpace::StateType>(i)->value = q[i];
    } else {
      c->as<ob::RealVectorStateSpace::StateType>(i)->values[0] = q[i];
    }
  }
}

Joints from_ompl(const ob::State* state) {
  const auto* c = state->as<ob::CompoundState>();
  Joints q;
  for (unsigned int i = 0; i < 6; ++i) {
    q[i] = kContinuous[i] ? c->as<ob::SO2StateSpace::StateType>(i)->value
                          : c->as<ob::RealVectorStateSpace::StateType>(i)->values[0];
  }
  return q;
}

// Samples from the program's streams instead of OMPL's generators.
class Sampler final : public ob::StateSampler {
 public:
  Sampler(const ob::StateSpace* space, std::unique_ptr<JointSearchSampler> draws)
      : ob::StateSampler(space), draws_(std::move(draws)) {}
  void sampleUniform(ob::State* state) override { to_ompl(draws_->uniform(), state); }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    to_ompl(draws_->uniform_near(from_ompl(near), distance), state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    to_ompl(draws_->gaussian(from_ompl(mean), stddev), state);
  }

 private:
  std::unique_ptr<JointSearchSampler> draws_;
};

class ValidityChecker final : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, JointSearchWorld* world)
      : ob::StateValidityChecker(si), world_(world) {}
  bool isValid(const ob::State* state) const override { return world_->valid(from_ompl(state)); }

 private:
  JointSearchWorld* world_;
};

class MotionValidator final : public ob::MotionValidator {
 public:
  MotionValidator(const ob::SpaceInformationPtr& si, JointSearchWorld* world)
      : ob::MotionValidator(si), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = world_->motion_free(from_ompl(s1), from_ompl(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const JointMotionCheck m = world_->check_motion(from_ompl(s1), from_ompl(s2));
    if (m.free) {
      ++valid_;
      return true;
    }
    if (last_valid.first != nullptr)
      si_->getStateSpace()->interpolate(s1, s2, m.last_free_fraction, last_valid.first);
    last_valid.second = m.last_free_fraction;
    ++invalid_;
    return false;
  }

 private:
  JointSearchWorld* world_;
};

// OMPL's global-seed trap: planners and the simplifier each own an `RNG rng_` seeded from OMPL's
// process-wide seed sequence (clock-seeded unless set before the first RNG exists), so their
// numbers would depend on every RNG made before them in the process. Reseeding each locally from
// the plan's seed makes it a function of the request alone, on any thread, in any order.
template <class P>
class Reseeded final : public P {
 public:
  Reseeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

class ReseededSimplifier final : public og::PathSimplifier {
 public:
  ReseededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si,
                            std::uint32_t seed) {
  if (name == "RRTConnect") return std::make_shared<Reseeded<og::RRTConnect>>(si, seed);
  if (name == "RRT") return std::make_shared<Reseeded<og::RRT>>(si, seed);
  if (name == "RRTstar") return std::make_shared<Reseeded<og::RRTstar>>(si, seed);
  if (name == "BiEST") return std::make_shared<Reseeded<og::BiEST>>(si, seed);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);  // no generator of its own
  return nullptr;
}

std::shared_ptr<ob::CompoundStateSpace> make_space(const JointSearchProblem& problem) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (std::size_t i = 0; i < 6; ++i) {
    if (kContinuous[i]) {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    } else {
      auto r = std::make_shared<ob::RealVectorStateSpace>(1);
      r->setBounds(problem.lower[i], problem.upper[i]);
      space->addSubspace(r, 1.0);
    }
  }
  return space;
}

class OmplJointSpaceSearch final : public JointSpaceSearch {
 public:
  JointSearchResult search(const JointSearchProblem& problem,
                           JointSearchWorld* world) const override;
};

JointSearchResult OmplJointSpaceSearch::search(const JointSearchProblem& problem,
                                               JointSearchWorld* world) const {
  auto space = make_space(problem);
  space->setStateSamplerAllocator([world](const ob::StateSpace* s) {
    return std::make_shared<Sampler>(s, world->make_sampler());
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, world));
  si->setMotionValidator(std::make_shared<MotionValidator>(si, world));
  si->setup();

  ob::ScopedState<> s(space);
  ob::ScopedState<> g(space);
  to_ompl(problem.start, s.get());
  to_ompl(problem.goal, g.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  // The first solution is enough: optimizing planners would otherwise run to their limit.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);
  ob::PlannerPtr planner = make_planner(problem.planner, si, problem.planner_seed);
  JointSearchResult result;
  if (!planner) return result;
  planner->setProblemDefinition(pdef);
  planner->setup();

  std::uint32_t evaluations = 0;
  const std::uint32_t limit = problem.max_iterations;
  ob::PlannerTerminationCondition ptc([&evaluations, limit] { return ++evaluations > limit; });
  if (problem.time_budget_s > 0.0) {
    ptc = ob::plannerOrTerminationCondition(
        ptc, ob::timedPlannerTerminationCondition(problem.time_budget_s));
  }
  const ob::PlannerStatus status = planner->solve(ptc);
  // The solution path owns copies of its states. LazyPRM leaks its roadmap's states unless it is
  // cleared before it is destroyed (seen under LeakSanitizer).
  planner->clear();
  result.iterations = std::min(evaluations, limit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION &&
      status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    return result;
  }
  result.outcome = status == ob::PlannerStatus::EXACT_SOLUTION ? JointSearchOutcome::kExact
                                                               : JointSearchOutcome::kApproximate;
  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  if (problem.simplify) {
    ReseededSimplifier simplifier(si, problem.simplifier_seed);
    // Shortcuts only: B-spline smoothing adds many states to check for little gain here.
    simplifier.reduceVertices(path);
    simplifier.shortcutPath(path);
    simplifier.reduceVertices(path);
  }
  result.path.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    result.path.push_back(from_ompl(path.getState(static_cast<unsigned int>(i))));
  }
  return result;
}

}  // namespace
}  // namespace telos::planners

/// The module's entry point (`kPlannerModuleEntryPoint`): its one search, for the process.
extern "C" __attribute__((visibility("default"))) const telos::planners::JointSpaceSearch*
telos_joint_space_search_v1() {
  // OMPL logs every plan at info level; keep warnings and errors only (a process-wide setting).
  static const bool quiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  static const telos::planners::OmplJointSpaceSearch search;
  (void)quiet;
  return &search;
}
