#include "telos/scenarios/simulation.hpp"

#include <cmath>
#include <utility>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/same_bits.hpp"
#include "telos/models/assist/blending.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/simulated_operator.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"
#include "telos/models/operator/task_tolerance.hpp"
#include "telos/models/operator/teleop_step.hpp"
#include "telos/scenarios/reference_planning.hpp"
#include "telos/scenarios/scenario_operator.hpp"
#include "telos/scenarios/simulated_plant.hpp"

namespace telos::scenarios {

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

PlantTick plant_tick(const Context<SimState>& ctx) { return {ctx.tick(), ctx.clock().dt()}; }

// Plant phase: the plant brings the arm up to date; the arm as sensed is what the rest of the
// tick (and the trace) sees.
class PlantSense final : public Component<SimState> {
 public:
  explicit PlantSense(const Plant& plant) : Component("plant", Phase::kPlant), plant_(plant) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState& state, RandomStream&) const override {
    UpdateStatus status = plant_.sense(plant_tick(ctx), state.plant);
    state.plant.sensed = state.plant.arm;
    return status;
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    for (int i = 1; i <= 6; ++i) {
      c->push_back({"q" + std::to_string(i), "rad",
                    "joint " + std::to_string(i) + ", physical actuator angle (docs/robot.md)"});
    }
    c->push_back({"gripper", "", "gripper closure, 0 open to 1 closed"});
  }
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    const models::ArmState& sensed = ctx.state().plant.sensed;
    for (int i = 0; i < 6; ++i) row.add(sensed.q[i]);
    row.add(sensed.gripper);
  }

 private:
  const Plant& plant_;
};

class Perception final : public Component<SimState> {
 public:
  Perception() : Component("perception", Phase::kPerception) {}
  UpdateStatus update(const Context<SimState>&, SimState& state, RandomStream&) const override {
    // The plant's frames of the sensed arm: one forward kinematics per configuration.
    state.tick.ee_pose = models::MicoKinematics::end_effector_pose(state.plant.arm_frames);
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    for (const char* axis : {"x", "y", "z"}) {
      c->push_back({std::string("ee_") + axis, "m", "end-effector position, base frame"});
    }
    for (const char* part : {"qw", "qx", "qy", "qz"}) {
      c->push_back({std::string("ee_") + part, "", "end-effector orientation, unit quaternion"});
    }
  }
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    const Pose& ee = ctx.state().tick.ee_pose;
    for (int i = 0; i < 3; ++i) row.add(ee.position[i]);
    row.add(ee.orientation.w());
    row.add(ee.orientation.x());
    row.add(ee.orientation.y());
    row.add(ee.orientation.z());
  }
};

void twist_columns(const std::string& prefix, const std::string& what,
                   std::vector<TraceColumn>* c) {
  const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i) {
    c->push_back({prefix + names[i], i < 3 ? "m/s" : "rad/s", what + ", base frame"});
  }
}

void add_twist(const Twist& twist, TraceRow& row) {
  for (int i = 0; i < 6; ++i) row.add(twist[i]);
}

class OperatorStep final : public Component<SimState> {
 public:
  explicit OperatorStep(const Parts& parts) : Component("operator", Phase::kOperator), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState& state,
                      RandomStream& rng) const override {
    TeleopSlice& teleop = state.teleop;
    models::OperatorInput input;
    input.tick = ctx.tick();
    input.ee_pose = state.tick.ee_pose;
    input.joints = state.plant.sensed.q;
    input.gripper_closure = state.plant.sensed.gripper;
    const models::TeleopOutput out =
        models::teleop_step(*p_.op, *p_.interface, *p_.references, input, &teleop.state, rng);
    teleop.status = out.op.status;
    teleop.signal = out.op.signal;
    if (out.op.intended_goal != models::kNoGoal) teleop.true_goal = out.op.intended_goal;
    state.tick.user = out.interface;
    const models::InterfaceOutput& user = state.tick.user;
    if (teleop.first_input_tick < 0 &&
        (user.twist.squaredNorm() > 0.0 || user.gripper_rate != 0.0 || user.mode_switched)) {
      teleop.first_input_tick = ctx.tick();
    }
    if (out.op.status == models::OperatorStatus::kNoReference) {
      return UpdateStatus::fail("no reference to goal '" + p_.goal_names[teleop.true_goal] + "': " +
                                std::string(models::replan_status_name(out.op.replan_status)));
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
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    const SimState& s = ctx.state();
    row.add(models::control_mode_name(s.tick.user.mode));
    add_twist(s.tick.user.twist, row);
    row.add(s.tick.user.gripper_rate);
    row.add(std::string_view(p_.goal_names[s.teleop.true_goal]));
    row.add(models::operator_status_name(s.teleop.status));
  }

 private:
  const Parts& p_;
};

class Autonomy final : public Component<SimState> {
 public:
  explicit Autonomy(const Parts& parts) : Component("autonomy", Phase::kAutonomy), p_(parts) {}
  UpdateStatus update(const Context<SimState>&, SimState& state, RandomStream&) const override {
    TickOutputs& tick = state.tick;
    // The goals and the field are the trial's constants: an arm that held still keeps u_r.
    if (tick.autonomy_pose && same_bits(*tick.autonomy_pose, tick.ee_pose)) {
      return UpdateStatus::ok();
    }
    models::potential_field_twists(tick.ee_pose, p_.goals, {}, p_.field, tick.autonomy);
    tick.autonomy_pose = tick.ee_pose;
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
  UpdateStatus update(const Context<SimState>& ctx, SimState& state, RandomStream&) const override {
    const TickOutputs& tick = state.tick;
    models::InferenceInput input;
    input.time_s = ctx.time();
    input.end_effector = tick.ee_pose;
    input.user_twist = tick.user.twist;
    input.user_twist_valid = tick.user.mode != models::ControlMode::kFinger;
    input.mode = tick.user.mode;
    input.autonomy_twists = tick.autonomy;
    input.goals = p_.goals;
    EstimationState& est = state.estimation;
    p_.bank.step(input, &est.bank);
    est.inferred = true;
    for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
      auto& records = est.records[e];
      if (records.size() < records.capacity()) {
        records.push_back(
            models::StepRecord::of(est.bank.estimators[e].belief, state.teleop.true_goal));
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
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    const EstimationState& s = ctx.state().estimation;
    for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
      const auto& est = s.bank.estimators[e];
      const bool adaptive = models::kAllEstimators[e] == models::EstimatorKind::kRbii2Adaptive;
      if (!s.inferred) {
        row.skip(2 + p_.goals.size() + (adaptive ? 1 : 0));
        continue;
      }
      row.add(std::string_view(p_.goal_names[est.map]));
      row.add(est.confidence);
      for (std::size_t g = 0; g < p_.goals.size(); ++g) row.add(est.belief.probability(g));
      if (adaptive) row.add(est.beta_mean);
    }
  }

 private:
  const Parts& p_;
};

class Arbitration final : public Component<SimState> {
 public:
  Arbitration(const Parts& parts, std::optional<models::EstimatorKind> assisting)
      : Component("arbitration", Phase::kArbitration), p_(parts), assisting_(assisting) {}
  UpdateStatus update(const Context<SimState>&, SimState& state, RandomStream&) const override {
    TickOutputs& tick = state.tick;
    tick.alpha = 0.0;
    tick.blended = tick.user.twist;
    if (assisting_ && state.estimation.inferred) {
      const auto& est = state.estimation.bank[*assisting_];
      tick.assist_goal = est.map;
      tick.alpha = models::blend_alpha(est.confidence, p_.bank.config());
      tick.blended = models::blend(tick.user.twist, tick.autonomy[est.map], tick.alpha);
    }
    return UpdateStatus::ok();
  }
  void declare_columns(std::vector<TraceColumn>* c) const override {
    c->push_back({"alpha", "", "blending weight α (docs/model.md); 0 without assistance"});
    c->push_back({"assist_goal", "", "the goal assistance pulls toward (empty without)"});
    twist_columns("ub_", "u_blend, the twist sent to the controller", c);
  }
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    const SimState& s = ctx.state();
    row.add(s.tick.alpha);
    if (assisting_ && s.estimation.inferred) {
      row.add(std::string_view(p_.goal_names[s.tick.assist_goal]));
    } else {
      row.skip();
    }
    add_twist(s.tick.blended, row);
  }

 private:
  const Parts& p_;
  std::optional<models::EstimatorKind> assisting_;
};

class Controller final : public Component<SimState> {
 public:
  explicit Controller(const Parts& parts)
      : Component("controller", Phase::kController), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState& state, RandomStream&) const override {
    const models::ArmCommand command{state.tick.blended, state.tick.user.gripper_rate};
    state.tick.joint_command = p_.controller.command(state.plant.sensed, state.plant.arm_frames,
                                                     command, ctx.clock().dt(), ctx.tick());
    return UpdateStatus::ok();
  }

 private:
  const Parts& p_;
};

// Integrate phase: the plant applies the joint command.
class PlantActuate final : public Component<SimState> {
 public:
  explicit PlantActuate(const Plant& plant)
      : Component("integrate", Phase::kIntegrate), plant_(plant) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState& state, RandomStream&) const override {
    const Actuation actuation{state.tick.joint_command, state.teleop.true_goal};
    return plant_.actuate(plant_tick(ctx), actuation, state.plant);
  }
  void declare_columns(std::vector<TraceColumn>* c) const override { plant_.declare_columns(c); }
  void record(const Context<SimState>& ctx, TraceRow& row) const override {
    plant_.record(plant_tick(ctx), ctx.state().plant, row);
  }

 private:
  const Plant& plant_;
};

// Task phase: `models::task_complete` (the gripper closed within tolerance of the intended goal)
// ends the trial.
class TaskCheck final : public Component<SimState> {
 public:
  explicit TaskCheck(const Parts& parts) : Component("task", Phase::kRecord), p_(parts) {}
  UpdateStatus update(const Context<SimState>& ctx, SimState& state, RandomStream&) const override {
    const models::ArmState& arm = state.plant.arm;
    if (arm.gripper < models::kClosedGripper) return UpdateStatus::ok();
    const Pose ee = models::MicoKinematics::end_effector_pose(state.plant.arm_frames);
    if (!models::task_complete(ee, p_.goals[state.teleop.true_goal].pose, arm.gripper)) {
      return UpdateStatus::ok();
    }
    state.task.completed_tick = ctx.tick();
    return UpdateStatus::terminate("goal-reached");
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
  p.op = make_scenario_operator(s);
  if (options_.make_operator) p.op = options_.make_operator(std::move(p.op));
  if (!p.op) throw InputError({s.name}, "the operator factory made no operator");
  p.references = references ? std::move(references)
                            : std::shared_ptr<const models::ReferenceProvider>(
                                  make_reference_provider(s, p.collision));
  p.field.v_max = s.assistance.max_linear.value_or(s.speeds.max_linear);
  p.field.w_max = s.speeds.max_angular;
  const double period = 1.0 / (s.trial.dt_s * s.inference.rate_hz);
  p.inference_period = std::max<std::int64_t>(1, std::llround(period));
  const std::int64_t ticks = Clock(s.trial.dt_s).ticks(s.trial.time_limit_s);
  p.max_steps = ticks / p.inference_period + 1;

  const PlantFactory make_plant = options_.plant ? options_.plant : make_simulated_plant;
  plant_ = make_plant(PlantParts{s, p.controller, p.collision});
  if (!plant_) throw InputError({s.name}, "the plant factory made no plant");

  kernel_ = std::make_unique<Kernel<SimState>>(Clock(s.trial.dt_s));
  kernel_->add(std::make_unique<PlantSense>(*plant_));
  kernel_->add(std::make_unique<Perception>());
  kernel_->add(std::make_unique<OperatorStep>(p));
  kernel_->add(std::make_unique<Autonomy>(p));
  kernel_->add(std::make_unique<Estimation>(p));
  kernel_->add(std::make_unique<Arbitration>(p, s.assistance.estimator));
  kernel_->add(std::make_unique<Controller>(p));
  kernel_->add(std::make_unique<PlantActuate>(*plant_));
  kernel_->add(std::make_unique<TaskCheck>(p));
}

Simulation::~Simulation() = default;

std::shared_ptr<const models::ReferenceProvider> Simulation::references() const {
  return parts_->references;
}

Context<SimState> Simulation::make_context(std::uint64_t seed) const {
  const Parts& p = *parts_;
  SimState state{models::CollisionWorld(p.collision)};
  state.plant.set_arm({scenario_.start, scenario_.start_gripper}, p.controller.kinematics());
  state.plant.sensed = state.plant.arm;
  state.plant.world.set_state(state.plant.arm, state.plant.arm_frames);
  state.tick.autonomy.assign(p.goals.size(), Twist::Zero());
  state.estimation.bank = p.bank.make_state(p.goals.size());
  for (auto& r : state.estimation.records) r.reserve(static_cast<std::size_t>(p.max_steps));
  // The operator's initial state draws from the operator's own stream (its intent schedule).
  RandomStream init = RandomStream::derive(seed, "operator-initial", 0);
  state.teleop.state = models::make_teleop_state(*p.op, *p.interface, init);
  state.teleop.true_goal = state.teleop.state.op.schedule.goal_at(0);
  state.plant.goal = state.teleop.true_goal;
  return kernel_->make_context(std::move(state), RunSeed{seed, 0});
}

TrialResult Simulation::run(std::uint64_t seed, TraceSink* trace) const {
  auto ctx = make_context(seed);
  TrialHooks hooks;
  hooks.trace = trace;
  return run(ctx, seed, hooks);
}

TrialResult Simulation::run(Context<SimState>& ctx, std::uint64_t seed,
                            const TrialHooks& hooks) const {
  const std::int64_t end = hooks.end_tick.value_or(ctx.clock().ticks(scenario_.trial.time_limit_s));
  TrialMonitor monitor(end, hooks.stop);
  if (hooks.trace != nullptr) kernel_->begin_trace(*hooks.trace);
  if (ctx.tick() < end) {
    RunHooks<SimState> loop;
    loop.sink = hooks.trace;
    if (hooks.before_tick) {
      loop.before_tick = [&](const Context<SimState>& c) {
        hooks.before_tick(c);
        return MonitorDecision::kContinue;
      };
    }
    loop.monitor = [&](const Context<SimState>& c, const KernelStatus& status) {
      if (hooks.after_tick) hooks.after_tick(c);
      return monitor(c, status);
    };
    (void)kernel_->run(ctx, loop);
  }
  if (hooks.trace != nullptr) hooks.trace->end();
  return result(ctx, monitor.status(), seed);
}

TrialResult Simulation::result(const Context<SimState>& ctx, const KernelStatus& status,
                               std::uint64_t seed) const {
  return result(ctx, TrialMonitor::status_of(ctx.state(), status), seed);
}

TrialResult Simulation::result(const Context<SimState>& ctx, TrialStatus status,
                               std::uint64_t seed) const {
  const SimState& s = ctx.state();
  TrialResult r;
  r.seed = seed;
  r.status = std::move(status);
  const double delta1 = scenario_.inference.delta1;
  for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
    const auto& records = s.estimation.records[e];
    if (records.empty()) continue;
    const bool probabilistic = models::kAllEstimators[e] != models::EstimatorKind::kAmnesic;
    r.estimators[e] = models::compute_metrics(records, delta1, probabilistic);
  }
  r.task.completed = s.task.completed_tick >= 0;
  r.task.ticks = ctx.tick();
  const std::int64_t first_input = s.teleop.first_input_tick;
  const std::int64_t start = first_input >= 0 ? first_input : 0;
  const std::int64_t stop = r.task.completed ? s.task.completed_tick + 1 : ctx.tick();
  r.task.time_s = static_cast<double>(std::max<std::int64_t>(0, stop - start)) * ctx.clock().dt();
  r.task.mode_switches = s.teleop.state.interface.mode_switches;
  r.task.collisions = s.plant.collisions;
  // Changes scheduled after the trial ended never happened.
  for (const auto& segment : s.teleop.state.op.schedule.segments()) {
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
