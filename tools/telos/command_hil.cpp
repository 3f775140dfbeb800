// `telos hil SCENARIO --robot udp://HOST:PORT | ros:PREFIX
//     [--input sim | --input evdev:DEV --map FILE | --input ros:TOPIC --map FILE
//      | --input log:FILE] ...`:
// one trial of a scenario against a robot driver, paced by the wall clock (docs/hardware.md,
// docs/ros.md for the kinova-ros driver and /joy).
//
// Argument parsing and printing only: the link and the input device come from
// `hardware::HilRig` (the one choice between UDP and ROS), the trial and its paced loop from
// `scenarios::run_hil_trial`. A ROS robot or input continues in `telos-ros`, which sits beside
// `telos` and links the ROS 1 bridge, so that `telos` itself loads no ROS library. Outputs are
// those of `telos run` (trace.csv, summary.json) plus timing.json.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "telos/child_process.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/clock.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/core/stop_signal.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/hil_rig.hpp"
#include "telos/hardware/hil_status_line.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/scenarios/hil_trial.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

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

/// The rig `--robot`, `--input` and `--map` name, for `scenario`'s interface.
hw::HilRigRequest rig_request(const HilArgs& args, const sc::Scenario& scenario) {
  hw::HilRigRequest r;
  r.robot = args.robot;
  r.input = args.input;
  r.map = args.map;
  r.joystick = scenario.interface == telos::models::InterfaceKind::kJoystick;
  r.interface_name = std::string(telos::models::interface_kind_name(scenario.interface));
  r.dt_s = scenario.trial.dt_s;
  r.quiet = args.quiet;
  return r;
}

/// summary.json and timing.json, then the notes on the input device and the link.
void write_outputs(const HilArgs& args, const sc::Scenario& scenario, const sc::HilRunOutcome& run,
                   hw::HilRig& rig, const std::filesystem::path& out, telos::OutputSet* outputs) {
  sc::SummaryProvenance provenance;
  provenance.command = telos::cli::command_line();
  provenance.overrides = telos::cli::parse_set_options(args.sets);
  outputs->write(out / "summary.json",
                 sc::summary_json(scenario, run.result, TELOS_VERSION, provenance));
  outputs->write(out / "timing.json", rig.timing_json(run.hil) + "\n");
  outputs->commit();
  const hw::InputDevice* input = rig.input();
  if (input != nullptr && input->fault() != hw::InputFault::kNone && !args.quiet) {
    std::printf("input: %s\n", input->fault_message().c_str());
  }
  for (const auto& note : rig.link_notes()) std::printf("%s\n", note.c_str());
}

void hil(const HilArgs& args, int* exit_code) {
  {
    hw::HilRigRequest names;
    names.robot = args.robot;
    names.input = args.input;
    if (hw::needs_ros(names) && hw::ros_rig() == nullptr) {
      telos::cli::hand_over("telos-ros", names.robot.starts_with("ros:") ? args.robot : args.input,
                            "this telos was built without ROS (the ROS 1 packages were not "
                            "found at configure time; see docs/ros.md)");
    }
  }
  // Every input is checked before anything moves.
  auto scenario = sc::load_scenario(args.scenario, telos::cli::parse_set_options(args.sets));
  if (args.seed) scenario.trial.seed = *args.seed;
  hw::HilRig rig(rig_request(args, scenario));
  const hw::StatusStyle style = status_style(args);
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
  // The operator is the device when there is one (a person, or a recorded session). The trial
  // (its references planned) is ready before the link and a /joy input join the network.
  sc::HilTrial trial(scenario, trial_options, scenario.trial.seed, rig.input());

  // From here on a stop signal ends the run with the arm stopped, not the process.
  const telos::core::StopSignal stop_signals(telos::core::StopPolicy::kHardware);
  if (args.realtime) {
    const hw::RealtimeResult rt = hw::request_realtime();
    if (!args.quiet && !rt.message.empty()) std::printf("realtime: %s\n", rt.message.c_str());
  }
  rig.connect();
  hw::Bridge bridge(rig.link(), hw::BridgeOptions{});
  hw::HilStatusLine status_line(style, stdout, scenario.trial.dt_s);
  sc::HilRunRequest request;
  request.pacer.dt_s = scenario.trial.dt_s;
  request.loop.stop_signal = &telos::core::StopSignal::flag();
  request.device = rig.input();
  request.prepared = [&args](const sc::HilTrial& t) {
    if (t.moved() && !args.quiet) {
      std::printf("hil: moving the arm to robot.start first (%.1f s planned)\n",
                  t.move_duration_s());
    }
  };
  request.after_tick = [&](std::int64_t tick, const telos::Context<sc::SimState>& ctx,
                           const hw::HilTickInput& in) {
    status_line.update(tick, tick_status(scenario, ctx.state(), bridge, in, ctx.clock().time(tick)));
  };
  sc::HilRunOutcome run;
  {
    telos::CsvTraceWriter trace(outputs.stage(out / "trace.csv"));
    request.trace = &trace;
    run = sc::run_hil_trial(trial, bridge, request);
  }
  status_line.finish();

  write_outputs(args, scenario, run, rig, out, &outputs);
  const bool interrupted = run.hil.stop == hw::HilStop::kInterrupted;
  const bool hardware_fault = run.hil.stop != hw::HilStop::kCompleted &&
                              run.hil.stop != hw::HilStop::kControllerFailed && !interrupted;
  print_outcome(args, scenario, run.result, run.hil, rig.link(), out, hardware_fault);
  if (interrupted) {
    *exit_code = telos::core::exit_code_for_signal(run.hil.signal);
  } else if (hardware_fault) {
    *exit_code = kExitHardwareFault;
  } else if (run.result.status.kind == sc::TrialStatus::Kind::kFailed) {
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
