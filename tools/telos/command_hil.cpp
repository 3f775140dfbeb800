// `telos hil SCENARIO --robot udp://HOST:PORT | ros:PREFIX
//     [--input sim | --input evdev:DEV --map FILE | --input ros:TOPIC --map FILE] ...`:
// one trial of a scenario against a robot driver, paced by the wall clock (docs/hardware.md,
// docs/ros.md for the kinova-ros driver and /joy).
//
// Each paced tick: the driver's newest joint angles and gripper become the arm state, the kernel
// (the simulation without its integrate phase) steps once, and the controller's joint velocities
// go to the driver. Outputs are those of `telos run` (trace.csv, summary.json) plus timing.json.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/evdev_input.hpp"
#include "telos/hardware/evdev_mapping.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/hil_status_line.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/hardware/udp_robot_link.hpp"
#include "telos/set_option.hpp"
#if TELOS_HAVE_ROS
#include "telos/hardware/ros/joy_mapping.hpp"
#include "telos/hardware/ros/ros_joy_input.hpp"
#include "telos/hardware/ros/ros_robot_link.hpp"
#endif
#include "telos/scenarios/external_arm_plant.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"

namespace {

namespace hw = telos::hardware;
namespace sc = telos::scenarios;

struct HilArgs {
  std::string scenario;
  std::string robot;
  std::string input = "sim";
  std::string map;
  std::optional<double> duration_s;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::vector<std::string> sets;
  std::string status = "auto";
  bool realtime = false;
  bool quiet = false;
};

constexpr int kExitControllerFailed = 3;  // like `telos run`: the kernel failed
constexpr int kExitHardwareFault = 4;     // the link, the driver or the pacer ended the run
[[maybe_unused]] constexpr double kRosConnectTimeoutS = 10.0;  // driver / joy publisher, s

/// Which operator input `--input` names.
struct InputChoice {
  enum class Kind : std::uint8_t { kSim, kEvdev, kRos };
  Kind kind = Kind::kSim;
  std::string where;  ///< the evdev device path or the ROS topic
};

InputChoice input_choice(const HilArgs& args) {
  if (args.input == "sim") {
    if (!args.map.empty()) {
      throw telos::InputError({"--map"},
                              "a mapping file needs --input evdev:/dev/input/eventN or ros:TOPIC");
    }
    return {};
  }
  for (const auto& [prefix, kind] :
       {std::pair{std::string_view("evdev:"), InputChoice::Kind::kEvdev},
        std::pair{std::string_view("ros:"), InputChoice::Kind::kRos}}) {
    if (args.input.starts_with(prefix) && args.input.size() > prefix.size()) {
      if (args.map.empty()) {
        throw telos::InputError({"--input"},
                                "--input " + std::string(prefix) + "... needs --map MAPFILE");
      }
      return {kind, args.input.substr(prefix.size())};
    }
  }
  throw telos::InputError(
      {"--input"},
      "expected 'sim', 'evdev:/dev/input/eventN' or 'ros:TOPIC', got '" + args.input + "'");
}

void check_device_kind(bool joystick, const std::string& map,
                       const telos::scenarios::Scenario& scenario) {
  if (joystick != (scenario.interface == telos::models::InterfaceKind::kJoystick)) {
    throw telos::InputError(
        {map}, std::string("the mapping is for a ") + (joystick ? "joystick" : "sip-n-puff") +
                   " but the scenario's interface is " +
                   std::string(telos::models::interface_kind_name(scenario.interface)));
  }
}

#if !TELOS_HAVE_ROS
[[noreturn]] void no_ros(const std::string& what) {
  throw telos::InputError({what},
                          "this telos was built without ROS (the ROS 1 packages were not "
                          "found at configure time; see docs/ros.md)");
}
#endif

/// SPEC §10's raw signal from one evdev sample. A press shorter than a tick still counts.
telos::models::DeviceSignal to_signal(const hw::InputSample& sample) {
  telos::models::DeviceSignal s;
  s.axes = {sample.x, sample.y, sample.twist};
  s.button = sample.mode_button || sample.mode_presses > 0;
  s.pressure = sample.pressure;
  return s;
}

hw::StatusStyle status_style(const HilArgs& args) {
  if (args.quiet || args.status == "none") return hw::StatusStyle::kNone;
  if (args.status == "auto") return hw::automatic_status_style(stdout);
  if (args.status == "live") return hw::StatusStyle::kLive;
  if (args.status == "lines") return hw::StatusStyle::kLines;
  throw telos::InputError({"--status"},
                          "expected auto, live, lines or none, got '" + args.status + "'");
}

/// The live status of the tick just stepped: the assisting estimator's view (RBII-2's without
/// assistance) and the link's health.
hw::HilStatus tick_status(const sc::Scenario& scenario, const sc::SimState& state,
                          const hw::Bridge& bridge, const hw::HilTickInput& in, double t_s) {
  const auto estimator =
      scenario.assistance.estimator.value_or(telos::models::EstimatorKind::kRbii2);
  hw::HilStatus s;
  s.t_s = t_s;
  s.mode = telos::models::control_mode_name(state.tick.user.mode);
  s.estimator = telos::models::estimator_name(estimator);
  s.map_goal = scenario.scene.goals()[state.estimation.bank.map(estimator)].goal.name;
  s.confidence = state.estimation.bank.confidence(estimator);
  s.alpha = state.tick.alpha;
  s.fresh = in.fresh;
  s.states_lost = bridge.link().counters().states.lost;
  s.ticks_without_state = bridge.report().ticks_without_state;
  return s;
}

/// Prints the outcome: the trial's table, the status, timing and overrun count, and the files
/// written; when no state ever arrived, only the failure.
void print_outcome(const HilArgs& args, const sc::Scenario& scenario, const sc::TrialResult& result,
                   const hw::HilResult& hil_result, const hw::RobotLink& link,
                   const std::filesystem::path& out, bool hardware_fault) {
  if (args.quiet && !hardware_fault) return;
  if (hil_result.kernel_ticks == 0) {
    // No state ever came: there was no trial, so no table of zeros and no files to point at.
    std::fprintf(stderr, "hil: %s; no state ever came from %s\n", hil_result.status_text().c_str(),
                 link.describe().c_str());
    return;
  }
  if (!args.quiet) std::fputs(sc::summary_table(scenario, result).c_str(), stdout);
  const auto& lateness = hil_result.timing.lateness;
  std::printf("hil: %s; %lld ticks on %s, lateness p50 %.3f ms p99 %.3f ms max %.3f ms, %s\n",
              hil_result.status_text().c_str(), static_cast<long long>(hil_result.kernel_ticks),
              link.describe().c_str(), lateness.p50_s * 1e3, lateness.p99_s * 1e3,
              lateness.max_s * 1e3, hil_result.overrun_text().c_str());
  if (!args.quiet) {
    std::printf("wrote %s, %s and %s\n", (out / "trace.csv").c_str(),
                (out / "summary.json").c_str(), (out / "timing.json").c_str());
  }
}

void hil(const HilArgs& args, int* exit_code) {
  // Every input is checked before anything moves.
  auto scenario = sc::load_scenario(args.scenario, telos::cli::parse_set_options(args.sets));
  if (args.seed) scenario.trial.seed = *args.seed;
  const bool ros_robot = args.robot.starts_with("ros:");
  hw::UdpLinkOptions link_options;
#if TELOS_HAVE_ROS
  hw::ros::RosLinkOptions ros_options;
  ros_options.dt_s = scenario.trial.dt_s;
  if (ros_robot) ros_options.prefix = hw::ros::parse_ros_robot_url(args.robot);
#else
  if (ros_robot) no_ros(args.robot);
#endif
  if (!ros_robot) link_options.driver = hw::parse_udp_url(args.robot);
  const InputChoice choice = input_choice(args);
  const hw::StatusStyle style = status_style(args);
  std::optional<hw::EvdevInput> input;
#if TELOS_HAVE_ROS
  std::optional<hw::ros::JoyMapping> joy_mapping;
  std::unique_ptr<hw::ros::RosJoyInput> joy;
#endif
  if (choice.kind == InputChoice::Kind::kEvdev) {
    hw::EvdevMapping mapping = hw::EvdevMapping::load(args.map);
    check_device_kind(mapping.kind == hw::InputDeviceKind::kJoystick, args.map, scenario);
    input.emplace(hw::EvdevInput::open(choice.where, std::move(mapping)));
  } else if (choice.kind == InputChoice::Kind::kRos) {
#if TELOS_HAVE_ROS
    joy_mapping = hw::ros::JoyMapping::load(args.map);
    check_device_kind(joy_mapping->kind == hw::InputDeviceKind::kJoystick, args.map, scenario);
#else
    no_ros(args.input);
#endif
  }
  const double duration_s = args.duration_s.value_or(scenario.trial.time_limit_s);
  if (!(duration_s > 0.0) || duration_s > 86400.0) {
    throw telos::InputError(
        {"--duration"}, "expected a duration in (0, 86400] s, got " + std::to_string(duration_s));
  }
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("out") / (scenario.name + "-hil")
                                        : std::filesystem::path(args.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec)
    throw telos::InputError({out.string()}, "cannot create the output folder: " + ec.message());

  const sc::Simulation sim(scenario, sc::SimulationOptions{.plant = sc::make_external_arm_plant});
  const std::uint64_t seed = scenario.trial.seed;
  auto ctx = sim.make_context(seed);
  const auto& kernel = sim.kernel();

  if (args.realtime) {
    const hw::RealtimeResult rt = hw::request_realtime();
    if (!args.quiet && !rt.message.empty()) std::printf("realtime: %s\n", rt.message.c_str());
  }
  // The link (and the /joy input) join the ROS graph only now that every input was checked.
  std::unique_ptr<hw::RobotLink> link_holder;
#if TELOS_HAVE_ROS
  hw::ros::RosRobotLink* ros_link = nullptr;
  if (ros_robot) {
    auto l = std::make_unique<hw::ros::RosRobotLink>(ros_options);
    ros_link = l.get();
    link_holder = std::move(l);
  }
  if (joy_mapping) {
    joy = std::make_unique<hw::ros::RosJoyInput>(choice.where, *joy_mapping);
  }
  if (ros_link != nullptr && !ros_link->wait_for_driver(kRosConnectTimeoutS) && !args.quiet) {
    std::printf("ros: the driver at %s did not connect within %.0f s\n", ros_options.prefix.c_str(),
                kRosConnectTimeoutS);
  }
  if (joy && !joy->wait_for_publisher(kRosConnectTimeoutS) && !args.quiet) {
    std::printf("ros: nothing publishes on %s yet\n", choice.where.c_str());
  }
#endif
  if (!link_holder) link_holder = std::make_unique<hw::UdpRobotLink>(link_options);
  hw::RobotLink& link = *link_holder;
  hw::Bridge bridge(link, hw::BridgeOptions{});
  hw::PacerOptions pacer_options;
  pacer_options.dt_s = scenario.trial.dt_s;
  hw::Pacer pacer(pacer_options);
  hw::HilRunOptions run_options;
  run_options.max_ticks = ctx.clock().ticks(duration_s);

  const auto trace_path = out / "trace.csv";
  const auto trace_tmp = out / "trace.csv.tmp";
  telos::KernelStatus status{telos::KernelStatus::Kind::kRunning, "", 0};
  hw::HilResult hil_result;
  hw::HilStatusLine status_line(style, stdout, scenario.trial.dt_s);
  {
    telos::CsvTraceWriter trace(trace_tmp);
    kernel.begin_trace(trace);
    bool input_fault_noted = false;
    hil_result = hw::run_hil(pacer, bridge, run_options, [&](const hw::HilTickInput& in) {
      auto& state = ctx.mutable_state();
      for (int j = 0; j < 6; ++j)
        state.plant.arm.q[j] = in.state->joint_angle[static_cast<std::size_t>(j)];
      state.plant.arm.gripper = in.state->gripper;
      state.plant.world.set_state(state.plant.arm);
      const hw::InputSample* sample_ptr = nullptr;
      if (input) sample_ptr = &input->poll();
#if TELOS_HAVE_ROS
      if (joy) sample_ptr = &joy->poll();
#endif
      if (sample_ptr != nullptr) {
        const hw::InputSample& sample = *sample_ptr;
        state.teleop.external_signal = to_signal(sample);
        if (!sample.connected && !input_fault_noted) {
          bridge.note_fault(hw::HilFault::kInputDevice);
          input_fault_noted = true;
        }
      }
      status = kernel.step(ctx, &trace);
      status_line.update(in.tick,
                         tick_status(scenario, ctx.state(), bridge, in, ctx.clock().time(in.tick)));
      hw::HilCommand cmd;
      if (status.kind == telos::KernelStatus::Kind::kFailed) {
        cmd.verdict = hw::HilCommand::Verdict::kFail;
        cmd.message = status.message;
        return cmd;
      }
      const auto& jc = ctx.state().tick.joint_command;
      for (int j = 0; j < 6; ++j) cmd.velocity[static_cast<std::size_t>(j)] = jc.qdot[j];
      cmd.gripper_rate = jc.gripper_rate;
      if (status.kind == telos::KernelStatus::Kind::kReachedTermination) {
        cmd.verdict = hw::HilCommand::Verdict::kFinish;
        cmd.message = status.message;
      }
      return cmd;
    });
    trace.end();
  }
  status_line.finish();
  std::filesystem::rename(trace_tmp, trace_path, ec);
  if (ec)
    throw telos::InputError({trace_path.string()}, "cannot rename into place: " + ec.message());

  sc::TrialResult result = sim.result(ctx, status, seed);
  const bool hardware_fault = hil_result.stop != hw::HilStop::kCompleted &&
                              hil_result.stop != hw::HilStop::kControllerFailed;
  if (hardware_fault) result.status = sc::TrialStatus::failed("hil: " + hil_result.status_text());
  sc::SummaryProvenance provenance;
  provenance.command = telos::cli::command_line();
  provenance.overrides = telos::cli::parse_set_options(args.sets);
  sc::write_file_atomically(out / "summary.json",
                            sc::summary_json(scenario, result, TELOS_VERSION, provenance));
  std::string timing = hil_result.to_json();
#if TELOS_HAVE_ROS
  if (ros_link != nullptr) {
    // The link's view of the driver's topics, beside the bridge's counters.
    timing.pop_back();
    timing += ",\"ros\":" + ros_link->report_json() + "}";
  }
#endif
  sc::write_file_atomically(out / "timing.json", timing + "\n");
  if (input && input->fault() != hw::InputFault::kNone && !args.quiet) {
    std::printf("input: %s\n", input->fault_message().c_str());
  }
#if TELOS_HAVE_ROS
  if (joy && joy->fault() != hw::InputFault::kNone && !args.quiet) {
    std::printf("input: %s\n", joy->fault_message().c_str());
  }
  if (ros_link != nullptr) {
    const hw::ros::RosLinkReport r = ros_link->report();
    if (r.master_lost) std::printf("ros: the master stopped answering\n");
    if (r.driver_gone) std::printf("ros: the driver disconnected\n");
  }
#endif
  print_outcome(args, scenario, result, hil_result, link, out, hardware_fault);
  if (hardware_fault) {
    *exit_code = kExitHardwareFault;
  } else if (result.status.kind == sc::TrialStatus::Kind::kFailed) {
    *exit_code = kExitControllerFailed;
  }
}

const bool hil_registered = telos::cli::register_command(
    {"hil", 30, [](CLI::App& app, int* exit_code) {
       auto args = std::make_shared<HilArgs>();
       auto* cmd =
           app.add_subcommand("hil", "run one trial against a robot driver (hardware in the loop)");
       cmd->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
       cmd->add_option("--robot", args->robot,
                       "robot driver: udp://HOST:PORT (127.0.0.1, [::1], localhost), or ros:PREFIX "
                       "for the kinova-ros "
                       "driver (e.g. ros:m1n6s200_driver)")
           ->required();
       cmd->add_option("--input", args->input,
                       "operator: 'sim' (simulated), 'evdev:/dev/input/eventN' (a real device) or "
                       "'ros:TOPIC' (sensor_msgs/Joy, e.g. ros:/joy)");
       cmd->add_option("--map", args->map,
                       "mapping file (evdev with --input evdev:..., joy with --input ros:...)");
       cmd->add_option("--duration", args->duration_s,
                       "run at most S seconds (default: the scenario's trial.time_limit_s)");
       cmd->add_option("--seed", args->seed, "root seed (default: the scenario's trial.seed)");
       cmd->add_option("--out", args->out, "output folder (default: out/<scenario name>-hil)");
       telos::cli::add_set_option(cmd, &args->sets);
       cmd->add_option("--status", args->status,
                       "live status (time, mode, MAP goal and confidence, alpha, link): auto (a "
                       "line rewritten in place on a terminal, else one line per second), live, "
                       "lines or none");
       cmd->add_flag("--realtime", args->realtime,
                     "ask for SCHED_FIFO and locked memory (best effort)");
       cmd->add_flag("--quiet", args->quiet, "print nothing unless the run ended by a fault");
       cmd->callback([args, exit_code] { hil(*args, exit_code); });
     }});

}  // namespace
