#include "telos/scenarios/simulation.hpp"

#include <cmath>
#include <utility>

#include "telos/core/check.hpp"
#include "telos/models/assist/blending.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/operator_factory.hpp"
#include "telos/models/operator/simulated_operator.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"
#include "telos/scenarios/reference_planning.hpp"

namespace telos::scenarios {

namespace {
constexpr double kGoalPositionTolerance = 0.02;  // m (docs/model.md, "Metrics")
constexpr double kGoalRotationTolerance = 0.1;   // rad
constexpr double kClosedGripper = 0.95;          // closure that counts as "closed"
}  // namespace

struct Simulation::Parts {
  std::vector<models::Goal> goals;
  std::vector<std::string> goal_names;  // outlive every trace row that points at them
  std::shared_ptr<const models::CollisionModel> collision;
  std::unique_ptr<models::ControlInterface> interface;
  std::unique_ptr<models::Operator> op;
  std::shared_ptr<const models::ReferenceProvider> references;
  models::EstimatorBank bank;
  models::ResolvedRateController controller;
  models::PotentialFieldConfig field;
  std::int64_t inference_period = 10;
  std::int64_t max_steps = 0;

  explicit Parts(const models::InferenceConfig& inference) : bank(inference) {}
};

namespace {

using Parts = Simulation::Parts;

class Perception final : public Component<SimState> {
 public:
  explicit Perception(const Parts& parts)
      : Component("perception", Phase::kPerception), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    next->ee_pose = p_.controller.kinematics().end_effector_pose(ctx.state().arm.q);
    next->q_seen = ctx.state().arm.q;
    next->gripper_seen = ctx.state().arm.gripper;
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    for (int i = 1; i <= 6; ++i) {
      c->push_back({"q" + std::to_string(i), "rad",
                    "joint " + std::to_string(i) + ", physical actuator angle (docs/robot.md)"});
    }
    c->push_back({"gripper", "", "gripper closure, 0 open to 1 closed"});
    for (const char* axis : {"x", "y", "z"}) {
      c->push_back({std::string("ee_") + axis, "m", "end-effector position, base frame"});
    }
    for (const char* part : {"qw", "qx", "qy", "qz"}) {
      c->push_back({std::string("ee_") + part, "", "end-effector orientation, unit quaternion"});
    }
  }
  void record(const Context<SimState>& ctx, TraceRow* row) const override {
    const SimState& s = ctx.state();
    for (int i = 0; i < 6; ++i) row->set(static_cast<std::size_t>(i), s.q_seen[i]);
    row->set(6, s.gripper_seen);
    for (int i = 0; i < 3; ++i) row->set(7 + static_cast<std::size_t>(i), s.ee_pose.position[i]);
    const Quat& q = s.ee_pose.orientation;
    row->set(10, q.w());
    row->set(11, q.x());
    row->set(12, q.y());
    row->set(13, q.z());
  }

 private:
  const Parts& p_;
};

void twist_columns(const std::string& prefix, const std::string& what,
                   std::vector<TraceColumn>* c) {
  const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i) {
    c->push_back({prefix + names[i], i < 3 ? "m/s" : "rad/s", what + ", base frame"});
  }
}

class OperatorStep final : public Component<SimState> {
 public:
  explicit OperatorStep(const Parts& parts) : Component("operator", Phase::kOperator), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next,
                      RandomStream* rng) const override {
    const SimState& s = ctx.state();
    models::OperatorOutput out;
    if (s.external_signal) {
      // A real device: its signal drives the interface; y_t follows the drawn schedule.
      out.signal = *s.external_signal;
      out.intended_goal = s.op.schedule.goal_at(ctx.tick());
      out.status = models::OperatorStatus::kMoving;
    } else {
      models::OperatorInput input;
      input.tick = ctx.tick();
      input.ee_pose = s.ee_pose;
      input.joints = s.arm.q;
      input.gripper_closure = s.arm.gripper;
      out = p_.op->step(input, *p_.interface, s.interface, *p_.references, &next->op, *rng);
    }
    next->op_status = out.status;
    if (out.intended_goal != models::kNoGoal && out.intended_goal != s.true_goal) {
      next->released_object = p_.collision->scene().goal_object(s.true_goal);
      next->true_goal = out.intended_goal;
    }
    next->user = p_.interface->step(out.signal, ctx.tick(), &next->interface);
    if (next->first_input_tick < 0 &&
        (next->user.twist.squaredNorm() > 0.0 || next->user.gripper_rate != 0.0 ||
         next->user.mode_switched)) {
      next->first_input_tick = ctx.tick();
    }
    if (out.status == models::OperatorStatus::kNoReference) {
      return UpdateStatus::fail("no reference to goal '" + p_.goal_names[next->true_goal] +
                                "': " + std::string(models::replan_status_name(out.replan_status)));
    }
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    c->push_back({"mode", "", "active control mode (docs/operator.md)"});
    twist_columns("uh_", "u_h, the user's command twist", c);
    c->push_back({"uh_gripper", "1/s", "the user's gripper rate, > 0 closes"});
    c->push_back({"true_goal", "", "the goal the operator wants at this tick (y_t)"});
    c->push_back({"operator", "", "what the operator is doing"});
  }
  void record(const Context<SimState>& ctx, TraceRow* row) const override {
    const SimState& s = ctx.state();
    row->set(0, models::control_mode_name(s.user.mode));
    for (int i = 0; i < 6; ++i) row->set(1 + static_cast<std::size_t>(i), s.user.twist[i]);
    row->set(7, s.user.gripper_rate);
    row->set(8, std::string_view(p_.goal_names[s.true_goal]));
    row->set(9, models::operator_status_name(s.op_status));
  }

 private:
  const Parts& p_;
};

class Autonomy final : public Component<SimState> {
 public:
  explicit Autonomy(const Parts& parts) : Component("autonomy", Phase::kAutonomy), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    models::potential_field_twists(ctx.state().ee_pose, p_.goals, {}, p_.field, next->autonomy);
    return UpdateStatus::ok();
  }

 private:
  const Parts& p_;
};

class Estimation final : public Component<SimState> {
 public:
  Estimation(const Parts& parts)
      : Component("estimation", Phase::kEstimation, Rate::every(parts.inference_period)),
        p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    const SimState& s = ctx.state();
    models::InferenceInput input;
    input.time_s = ctx.time();
    input.end_effector = s.ee_pose;
    input.user_twist = s.user.twist;
    input.user_twist_valid = s.user.mode != models::ControlMode::kFinger;
    input.mode = s.user.mode;
    input.autonomy_twists = s.autonomy;
    input.goals = p_.goals;
    p_.bank.step(input, &next->bank);
    next->inferred = true;
    for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
      auto& records = next->records[e];
      if (records.size() < records.capacity()) {
        records.push_back(models::StepRecord::of(next->bank.estimators[e].belief, s.true_goal));
      }
    }
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    for (const auto kind : models::kAllEstimators) {
      const std::string e(models::estimator_name(kind));
      c->push_back({e + ".map", "", e + ": most probable goal (ties to the lowest index)"});
      c->push_back({e + ".confidence", "", e + ": confidence C (Eq. 6)"});
      for (const auto& g : p_.goal_names) {
        c->push_back({e + ".p." + g, "", e + ": belief in goal " + g});
      }
      if (kind == models::EstimatorKind::kRbii2Adaptive) {
        c->push_back({e + ".beta_mean", "1/rad", e + ": posterior mean of beta"});
      }
    }
  }
  void record(const Context<SimState>& ctx, TraceRow* row) const override {
    const SimState& s = ctx.state();
    std::size_t col = 0;
    for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
      const auto& est = s.bank.estimators[e];
      const bool adaptive = models::kAllEstimators[e] == models::EstimatorKind::kRbii2Adaptive;
      if (!s.inferred) {
        col += 2 + p_.goals.size() + (adaptive ? 1 : 0);
        continue;
      }
      row->set(col++, std::string_view(p_.goal_names[est.map]));
      row->set(col++, est.confidence);
      for (std::size_t g = 0; g < p_.goals.size(); ++g) row->set(col++, est.belief.probability(g));
      if (adaptive) row->set(col++, est.beta_mean);
    }
  }

 private:
  const Parts& p_;
};

class Arbitration final : public Component<SimState> {
 public:
  Arbitration(const Parts& parts, std::optional<models::EstimatorKind> assisting)
      : Component("arbitration", Phase::kArbitration), p_(parts), assisting_(assisting) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    const SimState& s = ctx.state();
    next->alpha = 0.0;
    next->blended = s.user.twist;
    if (assisting_ && s.inferred) {
      const auto& est = s.bank[*assisting_];
      next->assist_goal = est.map;
      next->alpha = models::blend_alpha(est.confidence, p_.bank.config());
      next->blended = models::blend(s.user.twist, s.autonomy[est.map], next->alpha);
    }
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    c->push_back({"alpha", "", "blending weight α (docs/model.md); 0 without assistance"});
    c->push_back({"assist_goal", "", "the goal assistance pulls toward (empty without)"});
    twist_columns("ub_", "u_blend, the twist sent to the controller", c);
  }
  void record(const Context<SimState>& ctx, TraceRow* row) const override {
    const SimState& s = ctx.state();
    row->set(0, s.alpha);
    if (assisting_ && s.inferred) row->set(1, std::string_view(p_.goal_names[s.assist_goal]));
    for (int i = 0; i < 6; ++i) row->set(2 + static_cast<std::size_t>(i), s.blended[i]);
  }

 private:
  const Parts& p_;
  std::optional<models::EstimatorKind> assisting_;
};

class Controller final : public Component<SimState> {
 public:
  explicit Controller(const Parts& parts)
      : Component("controller", Phase::kController), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    const SimState& s = ctx.state();
    models::ArmCommand command{s.blended, s.user.gripper_rate};
    next->joint_command = p_.controller.command(s.arm, command, ctx.clock().dt(), ctx.tick());
    return UpdateStatus::ok();
  }

 private:
  const Parts& p_;
};

/// q ← q + q̇ dt unless the motion collides. With `move_arm` false (hardware in the loop: the
/// robot moves, the arm state is measured) only the check: a colliding command becomes zero.
class Integrate final : public Component<SimState> {
 public:
  Integrate(const Parts& parts, bool move_arm)
      : Component("integrate", Phase::kIntegrate), p_(parts), move_arm_(move_arm) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    const SimState& s = ctx.state();
    const models::ArmState to = p_.controller.integrate(s.arm, s.joint_command, ctx.clock().dt());
    models::MotionCheckOptions options;
    // The object of the intended goal is the one the hand closes around; right after a change
    // of intent the hand may still be inside the previous goal's object, which is left out
    // instead until the hand is clear of it.
    const auto goal_object = p_.collision->scene().goal_object(s.true_goal);
    options.request.ignore_object = s.released_object ? s.released_object : goal_object;
    const auto check = next->world.check_motion(s.arm, to, options);
    if (s.released_object && !check.in_collision) {
      models::CollisionRequest clear;
      clear.ignore_object = goal_object;
      if (!next->world.collide(to, clear).in_collision) next->released_object.reset();
    }
    if (check.in_collision) {
      ++next->collisions;
      next->last_collision_tick = ctx.tick();
      next->collision_a = check.pair.name_a;
      next->collision_b = check.pair.name_b;
      next->world.set_state(s.arm);
      if (!move_arm_) next->joint_command.qdot.setZero();
    } else if (move_arm_) {
      next->arm = to;
    } else {
      next->world.set_state(s.arm);
    }
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    c->push_back({"collision", "", "1 when this tick's motion was rejected as colliding"});
    c->push_back({"collision_a", "", "the arm body of that collision"});
    c->push_back({"collision_b", "", "the body it would have hit"});
  }
  void record(const Context<SimState>& ctx, TraceRow* row) const override {
    const SimState& s = ctx.state();
    const bool hit = s.last_collision_tick == ctx.tick();
    row->set(0, std::int64_t{hit ? 1 : 0});
    if (hit) {
      row->set(1, s.collision_a);
      row->set(2, s.collision_b);
    }
  }

 private:
  const Parts& p_;
  bool move_arm_;
};

class TaskMonitor final : public Component<SimState> {
 public:
  explicit TaskMonitor(const Parts& parts) : Component("task", Phase::kRecord), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState* next, RandomStream*) const override {
    const SimState& s = ctx.state();
    if (s.arm.gripper < kClosedGripper) return UpdateStatus::ok();
    const Pose ee = p_.controller.kinematics().end_effector_pose(s.arm.q);
    const Pose& goal = p_.goals[s.true_goal].pose;
    const double dp = (ee.position - goal.position).norm();
    const double dr = ee.orientation.angularDistance(goal.orientation);
    if (dp <= kGoalPositionTolerance && dr <= kGoalRotationTolerance) {
      next->completed_tick = ctx.tick();
      return UpdateStatus::terminate("goal-reached");
    }
    return UpdateStatus::ok();
  }

 private:
  const Parts& p_;
};

std::unique_ptr<models::ControlInterface> make_interface(const Scenario& s) {
  if (s.interface == models::InterfaceKind::kJoystick) {
    models::JoystickOptions o;
    o.speeds = s.speeds;
    o.dead_zone = s.thresholds.dead_zone;
    return std::make_unique<models::JoystickInterface>(o);
  }
  models::SipNPuffOptions o;
  o.speeds = s.speeds;
  o.soft_threshold = s.thresholds.soft_threshold;
  o.dead_band_threshold = s.thresholds.dead_band_threshold;
  o.hard_threshold = s.thresholds.hard_threshold;
  return std::make_unique<models::SipNPuffInterface>(o);
}

}  // namespace

Simulation::Simulation(Scenario scenario, SimulationOptions options)
    : Simulation(std::move(scenario), options, nullptr) {}

Simulation::Simulation(Scenario scenario, SimulationOptions options,
                       std::shared_ptr<const models::ReferenceProvider> references)
    : scenario_(std::move(scenario)), options_(options) {
  const Scenario& s = scenario_;
  parts_ = std::make_unique<Parts>(s.inference);
  Parts& p = *parts_;
  p.goals = s.scene.goal_list();
  for (const auto& g : p.goals) p.goal_names.push_back(g.name);
  p.collision = models::CollisionModel::make(s.scene);
  p.interface = make_interface(s);
  models::SimulatedOperatorConfig op;
  op.params = s.operator_params;
  op.goals = p.goals;
  op.intent = s.intent;
  op.dt_s = s.trial.dt_s;
  op.source = s.source;
  op.model = s.operator_model;
  p.op = models::make_operator(std::move(op), s.operator_log, s.interface);
  p.references = references ? std::move(references)
                            : std::shared_ptr<const models::ReferenceProvider>(
                                  make_reference_provider(s, p.collision));
  p.field.v_max = s.speeds.max_linear;
  p.field.w_max = s.speeds.max_angular;
  const double period = 1.0 / (s.trial.dt_s * s.inference.rate_hz);
  p.inference_period = std::max<std::int64_t>(1, std::llround(period));
  const std::int64_t ticks = Clock(s.trial.dt_s).ticks(s.trial.time_limit_s);
  p.max_steps = ticks / p.inference_period + 1;

  kernel_ = std::make_unique<Kernel<SimState>>(Clock(s.trial.dt_s));
  kernel_->add(std::make_unique<Perception>(p));
  kernel_->add(std::make_unique<OperatorStep>(p));
  kernel_->add(std::make_unique<Autonomy>(p));
  kernel_->add(std::make_unique<Estimation>(p));
  kernel_->add(std::make_unique<Arbitration>(p, s.assistance.estimator));
  kernel_->add(std::make_unique<Controller>(p));
  kernel_->add(std::make_unique<Integrate>(p, options_.integrate));
  kernel_->add(std::make_unique<TaskMonitor>(p));
}

Simulation::~Simulation() = default;

std::shared_ptr<const models::ReferenceProvider> Simulation::references() const {
  return parts_->references;
}

Context<SimState> Simulation::make_context(std::uint64_t seed) const {
  const Parts& p = *parts_;
  SimState state{models::CollisionWorld(p.collision)};
  state.arm = {scenario_.start, scenario_.start_gripper};
  state.world.set_state(state.arm);
  state.autonomy.assign(p.goals.size(), Twist::Zero());
  state.bank = p.bank.make_state(p.goals.size());
  for (auto& r : state.records) r.reserve(static_cast<std::size_t>(p.max_steps));
  auto ctx = kernel_->make_context(std::move(state), RunSeed{seed, 0});
  // The operator's initial state draws from the operator's own stream (its intent schedule).
  RandomStream init = RandomStream::derive(seed, "operator-initial", 0);
  ctx.mutable_state().op = p.op->initial_state(init);
  ctx.mutable_state().true_goal = ctx.state().op.schedule.goal_at(0);
  return ctx;
}

TrialResult Simulation::run(std::uint64_t seed, TraceSink* trace) const {
  auto ctx = make_context(seed);
  if (trace != nullptr) kernel_->begin_trace(*trace);
  const std::int64_t end = ctx.clock().ticks(scenario_.trial.time_limit_s);
  const KernelStatus status = kernel_->run_until(ctx, end, trace);
  if (trace != nullptr) trace->end();
  return result(ctx, status, seed);
}

TrialResult Simulation::result(const Context<SimState>& ctx, const KernelStatus& status,
                               std::uint64_t seed) const {
  const SimState& s = ctx.state();
  TrialResult r;
  r.seed = seed;
  switch (status.kind) {
    case KernelStatus::Kind::kReachedTermination:
      r.status = "goal-reached";
      break;
    case KernelStatus::Kind::kRunning:
      r.status = "time-limit";
      break;
    case KernelStatus::Kind::kFailed:
      r.status = "failed: " + status.message;
      break;
  }
  const double delta1 = scenario_.inference.delta1;
  for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
    if (s.records[e].empty()) continue;
    const bool probabilistic = models::kAllEstimators[e] != models::EstimatorKind::kAmnesic;
    r.estimators[e] = models::compute_metrics(s.records[e], delta1, probabilistic);
  }
  r.task.completed = s.completed_tick >= 0;
  r.task.ticks = ctx.tick();
  const std::int64_t start = s.first_input_tick >= 0 ? s.first_input_tick : 0;
  const std::int64_t stop = r.task.completed ? s.completed_tick + 1 : ctx.tick();
  r.task.time_s = static_cast<double>(std::max<std::int64_t>(0, stop - start)) * ctx.clock().dt();
  r.task.mode_switches = s.interface.mode_switches;
  r.task.collisions = s.collisions;
  // Changes scheduled after the trial ended never happened.
  for (const auto& segment : s.op.schedule.segments()) {
    if (segment.start_tick > 0 && segment.start_tick < ctx.tick()) ++r.task.intent_changes;
    if (segment.start_tick == 0 || segment.start_tick < ctx.tick()) r.intent.push_back(segment);
  }
  return r;
}

std::vector<std::pair<std::string, double>> TrialResult::metric_list() const {
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
    const std::string name(models::estimator_name(models::kAllEstimators[e]));
    for (const auto& f : estimators[e].fields()) out.emplace_back(name + "." + f.name, f.value);
  }
  out.emplace_back("task.completed", task.completed ? 1.0 : 0.0);
  out.emplace_back("task.time_s", task.time_s);
  out.emplace_back("task.mode_switches", static_cast<double>(task.mode_switches));
  out.emplace_back("task.collisions", static_cast<double>(task.collisions));
  out.emplace_back("task.intent_changes", static_cast<double>(task.intent_changes));
  out.emplace_back("task.ticks", static_cast<double>(task.ticks));
  return out;
}

}  // namespace telos::scenarios
