// `telos hil SCENARIO --robot udp://HOST:PORT | ros:PREFIX
//     [--input sim | --input evdev:DEV --map FILE | --input ros:TOPIC --map FILE
//      | --input log:FILE] ...`:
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
#include "telos/core/clock.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/evdev_input.hpp"
#include "telos/hardware/evdev_mapping.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/hil_status_line.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/hardware/recorded_input.hpp"
#include "telos/hardware/stop_signals.hpp"
#include "telos/hardware/udp_robot_link.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"
#if TELOS_HAVE_ROS
#include "telos/hardware/ros/joy_mapping.hpp"
#include "telos/hardware/ros/ros_joy_input.hpp"
#include "telos/hardware/ros/ros_robot_link.hpp"
#endif
#include "telos/scenarios/hil_trial.hpp"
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
  bool no_move_to_start = false;
};

constexpr int kExitControllerFailed = 3;  // like `telos run`: the kernel failed
constexpr int kExitHardwareFault = 4;     // the link, the driver or the pacer ended the run
[[maybe_unused]] constexpr double kRosConnectTimeoutS = 10.0;  // driver / joy publisher, s

/// Which operator input `--input` names.
struct InputChoice {
  enum class Kind : std::uint8_t { kSim, kEvdev, kRos, kLog };
  Kind kind = Kind::kSim;
  std::string where;  ///< the evdev device path or the ROS topic
};

InputChoice input_choice(const HilArgs& args) {
  if (args.input.starts_with("log:") && args.input.size() > 4) {
    if (!args.map.empty()) {
      throw telos::InputError({"--map"}, "a recorded device log (--input log:FILE) needs no --map");
    }
    return {InputChoice::Kind::kLog, args.input.substr(4)};
  }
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
      {"--input"}, "expected 'sim', 'evdev:/dev/input/eventN', 'ros:TOPIC' or 'log:FILE', got '" +
                       args.input + "'");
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

/// Raw signal (docs/operator.md) from one evdev sample. A press shorter than a tick still counts.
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
  s.mode = telos::models::control_mode_name(state.user.mode);
  s.estimator = telos::models::estimator_name(estimator);
  s.map_goal = scenario.scene.goals()[state.bank.map(estimator)].goal.name;
  s.confidence = state.bank.confidence(estimator);
  s.alpha = state.alpha;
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

/// The handshake, then the trial's decision on moving to `robot.start` from the arm's first
/// measured state (planned here, before the paced trial loop). Returns the handshake's ticks.
std::int64_t prepare_trial(const HilArgs& args, const hw::PacerOptions& pacer_options,
                           const hw::HilRunOptions& run_options, hw::Bridge* bridge,
                           sc::HilTrial* trial) {
  hw::Pacer handshake(pacer_options);
  std::int64_t ticks = 0;
  const auto first = hw::await_first_state(handshake, *bridge, run_options, &ticks);
  if (!first) return ticks;  // no driver, a bad state or a signal: run_hil ends at once
  trial->prepare(*first);
  if (trial->moved() && !args.quiet) {
    std::printf("hil: moving the arm to robot.start first (%.1f s planned)\n",
                trial->move_duration_s());
  }
  return ticks;
}

/// Where `--robot` points, checked before anything joins a network.
struct RobotChoice {
  bool ros = false;
  hw::UdpLinkOptions udp;
#if TELOS_HAVE_ROS
  hw::ros::RosLinkOptions ros_options;
#endif
};

RobotChoice robot_choice(const HilArgs& args, const sc::Scenario& scenario) {
  RobotChoice c;
  c.ros = args.robot.starts_with("ros:");
#if TELOS_HAVE_ROS
  c.ros_options.dt_s = scenario.trial.dt_s;
  if (c.ros) c.ros_options.prefix = hw::ros::parse_ros_robot_url(args.robot);
#else
  (void)scenario;
  if (c.ros) no_ros(args.robot);
#endif
  if (!c.ros) c.udp.driver = hw::parse_udp_url(args.robot);
  return c;
}

/// The run's link and input device. The one place that chooses between UDP and ROS.
struct Devices {
  std::unique_ptr<hw::InputDevice> input;  ///< null: the simulated operator
  std::unique_ptr<hw::RobotLink> link;
#if TELOS_HAVE_ROS
  std::optional<hw::ros::JoyMapping> joy_mapping;  ///< --input ros:…, until it connects
  hw::ros::RosRobotLink* ros_link = nullptr;
#endif
};

/// Opens the input device `--input` names (a ROS /joy input only loads its mapping here).
void open_input(const HilArgs& args, const InputChoice& choice, const sc::Scenario& scenario,
                Devices* d) {
  if (choice.kind == InputChoice::Kind::kEvdev) {
    hw::EvdevMapping mapping = hw::EvdevMapping::load(args.map);
    check_device_kind(mapping.kind == hw::InputDeviceKind::kJoystick, args.map, scenario);
    d->input =
        std::make_unique<hw::EvdevInput>(hw::EvdevInput::open(choice.where, std::move(mapping)));
  } else if (choice.kind == InputChoice::Kind::kLog) {
    d->input = std::make_unique<hw::RecordedInput>(
        hw::RecordedInput::load(choice.where, scenario.trial.dt_s));
  } else if (choice.kind == InputChoice::Kind::kRos) {
#if TELOS_HAVE_ROS
    d->joy_mapping = hw::ros::JoyMapping::load(args.map);
    check_device_kind(d->joy_mapping->kind == hw::InputDeviceKind::kJoystick, args.map, scenario);
#else
    no_ros(args.input);
#endif
  }
}

/// Makes the link (and the /joy input): they join the ROS graph only now that every input was
/// checked.
void connect(const HilArgs& args, const RobotChoice& robot, const InputChoice& choice, Devices* d) {
#if TELOS_HAVE_ROS
  if (robot.ros) {
    auto l = std::make_unique<hw::ros::RosRobotLink>(robot.ros_options);
    d->ros_link = l.get();
    d->link = std::move(l);
    if (!d->ros_link->wait_for_driver(kRosConnectTimeoutS) && !args.quiet) {
      std::printf("ros: the driver at %s did not connect within %.0f s\n",
                  robot.ros_options.prefix.c_str(), kRosConnectTimeoutS);
    }
  }
  if (d->joy_mapping) {
    auto joy = std::make_unique<hw::ros::RosJoyInput>(choice.where, *d->joy_mapping);
    if (!joy->wait_for_publisher(kRosConnectTimeoutS) && !args.quiet) {
      std::printf("ros: nothing publishes on %s yet\n", choice.where.c_str());
    }
    d->input = std::move(joy);
  }
#else
  (void)args;
  (void)choice;
#endif
  if (!d->link) d->link = std::make_unique<hw::UdpRobotLink>(robot.udp);
}

/// The paced trial: trace rows into `out`/trace.csv, one status line per tick stepped.
hw::HilResult run_trial(const sc::Scenario& scenario, hw::StatusStyle style,
                        const std::filesystem::path& out, Devices* d, hw::Bridge* bridge,
                        hw::Pacer* pacer, const hw::HilRunOptions& run_options,
                        sc::HilTrial* trial, telos::OutputSet* outputs) {
  hw::HilStatusLine status_line(style, stdout, scenario.trial.dt_s);
  hw::HilResult hil_result;
  {
    telos::CsvTraceWriter trace(outputs->stage(out / "trace.csv"));
    trial->simulation().kernel().begin_trace(trace);
    bool input_fault_noted = false;
    hil_result = hw::run_hil(*pacer, *bridge, run_options, [&](const hw::HilTickInput& in) {
      const hw::InputSample* sample = d->input ? &d->input->poll() : nullptr;
      telos::models::DeviceSignal signal;
      if (sample != nullptr) {
        signal = to_signal(*sample);
        if (!sample->connected && !input_fault_noted) {
          bridge->note_fault(hw::HilFault::kInputDevice);
          input_fault_noted = true;
        }
      }
      const std::int64_t tick = trial->trial_ticks_run();
      hw::HilCommand cmd = trial->step(in, sample != nullptr ? &signal : nullptr, &trace);
      if (trial->trial_ticks_run() > tick) {
        status_line.update(tick, tick_status(scenario, trial->context().state(), *bridge, in,
                                             trial->context().clock().time(tick)));
      }
      return cmd;
    });
    trace.end();
  }
  status_line.finish();
  hil_result.move_ticks = trial->move_ticks();
  hil_result.kernel_ticks = trial->trial_ticks_run();
  return hil_result;
}

/// The trial's status as the summary writes it: the run's end when the link, the driver, the
/// pacer, a signal or an exception ended it, else the kernel's.
void apply_run_status(const hw::HilResult& hil_result, sc::TrialResult* result) {
  switch (hil_result.stop) {
    case hw::HilStop::kCompleted:
      return;
    case hw::HilStop::kInterrupted:
      result->status = "interrupted";
      return;
    case hw::HilStop::kControllerFailed:
      // An exception inside a tick, or a move to the start that never arrived: the kernel
      // never got to say so.
      if (!result->status.starts_with("failed")) result->status = "failed: " + hil_result.message;
      return;
    default:
      result->status = "failed: hil: " + hil_result.status_text();
  }
}

/// summary.json and timing.json (with the ROS link's report when there is one).
void write_outputs(const HilArgs& args, const sc::Scenario& scenario, const sc::TrialResult& result,
                   const hw::HilResult& hil_result, const Devices& d,
                   const std::filesystem::path& out, telos::OutputSet* outputs) {
  sc::SummaryProvenance provenance;
  provenance.command = telos::cli::command_line();
  provenance.overrides = telos::cli::parse_set_options(args.sets);
  outputs->write(out / "summary.json",
                 sc::summary_json(scenario, result, TELOS_VERSION, provenance));
  std::string timing = hil_result.to_json();
#if TELOS_HAVE_ROS
  if (d.ros_link != nullptr) {
    // The link's view of the driver's topics, beside the bridge's counters.
    timing.pop_back();
    timing += ",\"ros\":" + d.ros_link->report_json() + "}";
  }
#endif
  outputs->write(out / "timing.json", timing + "\n");
  outputs->commit();
  if (d.input && d.input->fault() != hw::InputFault::kNone && !args.quiet) {
    std::printf("input: %s\n", d.input->fault_message().c_str());
  }
#if TELOS_HAVE_ROS
  if (d.ros_link != nullptr) {
    const hw::ros::RosLinkReport r = d.ros_link->report();
    if (r.master_lost) std::printf("ros: the master stopped answering\n");
    if (r.driver_gone) std::printf("ros: the driver disconnected\n");
  }
#endif
}

void hil(const HilArgs& args, int* exit_code) {
  // Every input is checked before anything moves.
  auto scenario = sc::load_scenario(args.scenario, telos::cli::parse_set_options(args.sets));
  if (args.seed) scenario.trial.seed = *args.seed;
  const RobotChoice robot = robot_choice(args, scenario);
  const InputChoice choice = input_choice(args);
  const hw::StatusStyle style = status_style(args);
  Devices devices;
  open_input(args, choice, scenario, &devices);
  const double duration_s = args.duration_s.value_or(scenario.trial.time_limit_s);
  if (!(duration_s > 0.0) || duration_s > 86400.0) {
    throw telos::InputError(
        {"--duration"}, "expected a duration in (0, 86400] s, got " + std::to_string(duration_s));
  }
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path("out") / (scenario.name + "-hil")
                                        : std::filesystem::path(args.out);
  // The three files appear together at the end; a run that throws leaves none of them.
  telos::OutputSet outputs;
  outputs.create_directories(out);

  sc::HilTrialOptions trial_options;
  trial_options.trial_ticks = telos::Clock(scenario.trial.dt_s).ticks(duration_s);
  trial_options.move_to_start = !args.no_move_to_start;
  sc::HilTrial trial(scenario, trial_options, scenario.trial.seed);

  // From here on a stop signal ends the run with the arm stopped, not the process.
  const hw::StopSignals stop_signals;
  if (args.realtime) {
    const hw::RealtimeResult rt = hw::request_realtime();
    if (!args.quiet && !rt.message.empty()) std::printf("realtime: %s\n", rt.message.c_str());
  }
  connect(args, robot, choice, &devices);
  hw::Bridge bridge(*devices.link, hw::BridgeOptions{});
  hw::PacerOptions pacer_options;
  pacer_options.dt_s = scenario.trial.dt_s;
  hw::HilRunOptions run_options;
  run_options.stop_signal = &hw::StopSignals::flag();
  // The handshake first: the move to the start is planned from where the arm is. A refusal
  // throws; the bridge's destructor then stops the arm.
  const std::int64_t handshake_ticks =
      prepare_trial(args, pacer_options, run_options, &bridge, &trial);
  run_options.max_ticks = trial.max_loop_ticks();
  hw::Pacer pacer(pacer_options);
  hw::HilResult hil_result =
      run_trial(scenario, style, out, &devices, &bridge, &pacer, run_options, &trial, &outputs);
  hil_result.handshake_ticks += handshake_ticks;

  sc::TrialResult result = trial.result();
  apply_run_status(hil_result, &result);
  write_outputs(args, scenario, result, hil_result, devices, out, &outputs);
  const bool interrupted = hil_result.stop == hw::HilStop::kInterrupted;
  const bool hardware_fault = hil_result.stop != hw::HilStop::kCompleted &&
                              hil_result.stop != hw::HilStop::kControllerFailed && !interrupted;
  print_outcome(args, scenario, result, hil_result, *devices.link, out, hardware_fault);
  if (interrupted) {
    *exit_code = hw::exit_code_for_signal(hil_result.signal);
  } else if (hardware_fault) {
    *exit_code = kExitHardwareFault;
  } else if (result.status.starts_with("failed")) {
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
                       "operator: 'sim' (simulated), 'evdev:/dev/input/eventN' (a real device), "
                       "'ros:TOPIC' (sensor_msgs/Joy, e.g. ros:/joy) or 'log:FILE' (a recorded "
                       "device log)");
       cmd->add_option("--map", args->map,
                       "mapping file (evdev with --input evdev:..., joy with --input ros:...)");
       cmd->add_option("--duration", args->duration_s,
                       "run at most S seconds (default: the scenario's trial.time_limit_s)");
       cmd->add_option("--seed", args->seed, "root seed (default: the scenario's trial.seed)")
           ->check(telos::cli::seed_check());
       cmd->add_option("--out", args->out, "output folder (default: out/<scenario name>-hil)");
       telos::cli::add_set_option(cmd, &args->sets);
       cmd->add_option("--status", args->status,
                       "live status (time, mode, MAP goal and confidence, alpha, link): auto (a "
                       "line rewritten in place on a terminal, else one line per second), live, "
                       "lines or none");
       cmd->add_flag("--realtime", args->realtime,
                     "ask for SCHED_FIFO and locked memory (best effort)");
       cmd->add_flag("--no-move-to-start", args->no_move_to_start,
                     "refuse to run when the arm is away from robot.start instead of moving it "
                     "there first (docs/hardware.md)");
       cmd->add_flag("--quiet", args->quiet, "print nothing unless the run ended by a fault");
       cmd->callback([args, exit_code] { hil(*args, exit_code); });
     }});

}  // namespace
