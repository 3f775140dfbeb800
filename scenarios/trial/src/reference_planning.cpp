#include "telos/scenarios/reference_planning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "telos/core/input_error.hpp"
#include "telos/models/operator/straight_line_reference.hpp"
#include "telos/planners/plan_cache.hpp"
#include "telos/planners/reference_planner.hpp"

namespace telos::scenarios {

namespace {

/// A planned joint-space reference seen as the operator sees it: the end effector's path, by
/// arc length. Progress moves forward only: the nearest sample is searched from the hint on,
/// over the next `kSearchM` of path.
class PlannedReference final : public models::OperatorReference {
 public:
  explicit PlannedReference(std::shared_ptr<const planners::ReferenceTrajectory> trajectory)
      : trajectory_(std::move(trajectory)) {}

  double length_m() const override { return trajectory_->arc_length(); }
  Pose final_pose() const override { return trajectory_->samples().back().end_effector; }

  models::ReferenceTarget look_ahead(const Vec3& ee_position, double progress_hint_m,
                                     double look_ahead_m) const override {
    constexpr double kSearchM = 0.25;
    const auto samples = trajectory_->samples();
    const auto before = [](const planners::TrajectoryPoint& p, double s) {
      return p.arc_length_m < s;
    };
    const auto first = std::lower_bound(samples.begin(), samples.end(), progress_hint_m, before);
    // The first nearest sample in the window. Arc length is the end effector's path length, so
    // a sample s metres of arc after another lies within s of it, and no nearer the end effector
    // than that one's distance less s: samples that cannot come nearer than the best so far
    // (with a nanometre to spare for rounding) are skipped unread, which changes no answer.
    constexpr double kSlackM = 1e-9;
    double best = std::numeric_limits<double>::infinity();
    double best_m = best;
    double progress = progress_hint_m;
    // The window: arc lengths from the hint to kSearchM beyond it (they never decrease).
    const auto end = std::upper_bound(
        first, samples.end(), progress_hint_m + kSearchM,
        [](double s, const planners::TrajectoryPoint& p) { return s < p.arc_length_m; });
    for (auto it = first; it != end;) {
      const double d = (it->end_effector.position - ee_position).squaredNorm();
      const double distance = std::sqrt(d);
      if (d < best) {
        best = d;
        best_m = distance;
        progress = it->arc_length_m;
      }
      const double skip_below = it->arc_length_m + (distance - best_m) - kSlackM;
      it = std::lower_bound(it + 1, end, skip_below, before);
    }
    progress = std::clamp(std::max(progress, progress_hint_m), 0.0, length_m());
    const double target = std::min(progress + look_ahead_m, length_m());
    models::ReferenceTarget out;
    out.pose = trajectory_->at_arc_length(target).end_effector;
    out.progress_m = progress;
    out.at_end = target >= length_m();
    return out;
  }

 private:
  std::shared_ptr<const planners::ReferenceTrajectory> trajectory_;
};

/// Plans with OMPL through a shared cache. A plan depends only on its request (the planners
/// library seeds every random choice from the request's seed), so a replan mid-trial gives the
/// same reference on any thread and in any order.
class PlannerProvider final : public models::ReferenceProvider {
 public:
  PlannerProvider(const Scenario& scenario, std::shared_ptr<const models::CollisionModel> collision)
      : planner_(std::move(collision)), settings_(scenario.planner), dt_s_(scenario.trial.dt_s) {
    const auto& goals = planner_.model().scene().goals();
    for (std::size_t g = 0; g < goals.size(); ++g) {
      models::ReplanRequest request;
      request.joints = scenario.start;
      request.goal_index = g;
      request.goal_pose = goals[g].goal.pose;
      const auto result = plan_result(request, scenario.start_gripper);
      if (result->status != planners::PlanStatus::kExact &&
          result->status != planners::PlanStatus::kApproximate) {
        throw InputError(g < scenario.goal_locations.size() ? scenario.goal_locations[g]
                                                            : InputLocation(scenario.source),
                         "goals[" + std::to_string(g) + "] '" + goals[g].goal.name +
                             "': no reference from the start configuration (" +
                             std::string(planners::plan_status_name(result->status)) + ": " +
                             result->message + ")");
      }
    }
  }

  models::ReplanResult plan(const models::ReplanRequest& request) const override {
    const auto result = plan_result(request, 0.0);
    models::ReplanResult out;
    out.status = models::ReplanStatus::kOk;
    if (result->status == planners::PlanStatus::kExact ||
        result->status == planners::PlanStatus::kApproximate) {
      out.reference = std::make_shared<PlannedReference>(result->trajectory);
      return out;
    }
    // A replan mid-trial can start where no plan can: the hand inside the object it was about
    // to grasp when the intent changed (the collision check leaves that object out), or where
    // no path is found within the budget. The operator then backs out along a straight line
    // to the new goal, as a person would; every goal had a plan from the start.
    out.reference =
        std::make_shared<models::StraightLineReference>(request.ee_pose, request.goal_pose);
    out.message =
        std::string("straight line: ") + std::string(planners::plan_status_name(result->status));
    return out;
  }

 private:
  std::shared_ptr<const planners::PlanResult> plan_result(const models::ReplanRequest& r,
                                                          double gripper) const {
    planners::PlanRequest request;
    request.start = models::ArmState{r.joints, gripper};
    request.goal = r.goal_pose;
    request.goal_object = planner_.model().scene().goal_object(r.goal_index);
    request.approach_distance_m = settings_.approach_offset_m;
    request.planner = settings_.name;
    request.max_iterations = static_cast<std::uint32_t>(settings_.max_iterations);
    request.seed = settings_.seed;
    request.timing.dt_s = dt_s_;
    return cache_.get(planner_, request);
  }

  planners::ReferencePlanner planner_;
  PlannerSettings settings_;
  double dt_s_;
  mutable planners::PlanCache cache_{planners::PlanStore::from_environment()};
};

}  // namespace

std::unique_ptr<models::ReferenceProvider> make_reference_provider(
    const Scenario& scenario, std::shared_ptr<const models::CollisionModel> collision) {
  if (scenario.planner.name == "straight-line") {
    return std::make_unique<models::StraightLineProvider>();
  }
  return std::make_unique<PlannerProvider>(scenario, std::move(collision));
}

}  // namespace telos::scenarios
