// `telos hil SCENARIO --robot udp://HOST:PORT [--input sim | --input evdev:DEV --map FILE] ...`:
// one trial of a scenario against a robot driver, paced by the wall clock (docs/hardware.md).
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
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/hardware/udp_robot_link.hpp"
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
  bool realtime = false;
  bool quiet = false;
};

constexpr int kExitControllerFailed = 3;  // like `telos run`: the kernel failed
constexpr int kExitHardwareFault = 4;     // the link, the driver or the pacer ended the run

/// The device path of `--input evdev:PATH`, or nothing for `--input sim`.
std::optional<std::string> evdev_path(const HilArgs& args) {
  constexpr std::string_view kPrefix = "evdev:";
  if (args.input == "sim") {
    if (!args.map.empty()) {
      throw telos::InputError({"--map"}, "a mapping file needs --input evdev:/dev/input/eventN");
    }
    return std::nullopt;
  }
  if (args.input.starts_with(kPrefix) && args.input.size() > kPrefix.size()) {
    if (args.map.empty()) {
      throw telos::InputError({"--input"}, "--input evdev:... needs --map MAPFILE");
    }
    return args.input.substr(kPrefix.size());
  }
  throw telos::InputError({"--input"},
                          "expected 'sim' or 'evdev:/dev/input/eventN', got '" + args.input + "'");
}

/// SPEC §10's raw signal from one evdev sample. A press shorter than a tick still counts.
telos::models::DeviceSignal to_signal(const hw::InputSample& sample) {
  telos::models::DeviceSignal s;
  s.axes = {sample.x, sample.y, sample.twist};
  s.button = sample.mode_button || sample.mode_presses > 0;
  s.pressure = sample.pressure;
  return s;
}

void hil(const HilArgs& args, int* exit_code) {
  // Every input is checked before anything moves.
  std::vector<sc::Override> overrides;
  for (const auto& s : args.sets) overrides.push_back(sc::parse_override(s));
  auto scenario = sc::load_scenario(args.scenario, overrides);
  if (args.seed) scenario.trial.seed = *args.seed;
  hw::UdpLinkOptions link_options;
  link_options.driver = hw::parse_udp_url(args.robot);
  const std::optional<std::string> device = evdev_path(args);
  std::optional<hw::EvdevInput> input;
  if (device) {
    hw::EvdevMapping mapping = hw::EvdevMapping::load(args.map);
    const bool joystick = mapping.kind == hw::InputDeviceKind::kJoystick;
    if (joystick != (scenario.interface == telos::models::InterfaceKind::kJoystick)) {
      throw telos::InputError(
          {args.map}, std::string("the mapping is for a ") +
                          (joystick ? "joystick" : "sip-n-puff") +
                          " but the scenario's interface is " +
                          std::string(telos::models::interface_kind_name(scenario.interface)));
    }
    input.emplace(hw::EvdevInput::open(*device, std::move(mapping)));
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

  const sc::Simulation sim(scenario, sc::SimulationOptions{.integrate = false});
  const std::uint64_t seed = scenario.trial.seed;
  auto ctx = sim.make_context(seed);
  const auto& kernel = sim.kernel();

  if (args.realtime) {
    const hw::RealtimeResult rt = hw::request_realtime();
    if (!args.quiet && !rt.message.empty()) std::printf("realtime: %s\n", rt.message.c_str());
  }
  hw::UdpRobotLink link(link_options);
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
  {
    telos::CsvTraceWriter trace(trace_tmp);
    kernel.begin_trace(trace);
    bool input_fault_noted = false;
    hil_result = hw::run_hil(pacer, bridge, run_options, [&](const hw::HilTickInput& in) {
      auto& state = ctx.mutable_state();
      for (int j = 0; j < 6; ++j)
        state.arm.q[j] = in.state->joint_angle[static_cast<std::size_t>(j)];
      state.arm.gripper = in.state->gripper;
      state.world.set_state(state.arm);
      if (input) {
        const hw::InputSample& sample = input->poll();
        state.external_signal = to_signal(sample);
        if (!sample.connected && !input_fault_noted) {
          bridge.note_fault(hw::HilFault::kInputDevice);
          input_fault_noted = true;
        }
      }
      status = kernel.step(ctx, &trace);
      hw::HilCommand cmd;
      if (status.kind == telos::KernelStatus::Kind::kFailed) {
        cmd.verdict = hw::HilCommand::Verdict::kFail;
        cmd.message = status.message;
        return cmd;
      }
      const auto& jc = ctx.state().joint_command;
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
  std::filesystem::rename(trace_tmp, trace_path, ec);
  if (ec)
    throw telos::InputError({trace_path.string()}, "cannot rename into place: " + ec.message());

  sc::TrialResult result = sim.result(ctx, status, seed);
  const bool hardware_fault = hil_result.stop != hw::HilStop::kCompleted &&
                              hil_result.stop != hw::HilStop::kControllerFailed;
  if (hardware_fault) result.status = "failed: hil: " + hil_result.status_text();
  sc::write_file_atomically(out / "summary.json",
                            sc::summary_json(scenario, result, TELOS_VERSION));
  sc::write_file_atomically(out / "timing.json", hil_result.to_json() + "\n");
  if (input && input->fault() != hw::InputFault::kNone && !args.quiet) {
    std::printf("input: %s\n", input->fault_message().c_str());
  }
  if (!args.quiet || hardware_fault) {
    if (!args.quiet) std::fputs(sc::summary_table(scenario, result).c_str(), stdout);
    const auto& lateness = hil_result.timing.lateness;
    std::printf(
        "hil: %s; %lld ticks on %s, lateness p50 %.3f ms p99 %.3f ms max %.3f ms, "
        "%lld overruns\n",
        hil_result.status_text().c_str(), static_cast<long long>(hil_result.kernel_ticks),
        link.describe().c_str(), lateness.p50_s * 1e3, lateness.p99_s * 1e3, lateness.max_s * 1e3,
        static_cast<long long>(hil_result.timing.overruns));
    if (!args.quiet) {
      std::printf("wrote %s, %s and %s\n", trace_path.c_str(), (out / "summary.json").c_str(),
                  (out / "timing.json").c_str());
    }
  }
  if (hardware_fault) {
    *exit_code = kExitHardwareFault;
  } else if (result.status.starts_with("failed")) {
    *exit_code = kExitControllerFailed;
  }
}

const bool registered = telos::cli::register_command(
    {"hil", 30, [](CLI::App& app, int* exit_code) {
       auto args = std::make_shared<HilArgs>();
       auto* cmd =
           app.add_subcommand("hil", "run one trial against a robot driver (hardware in the loop)");
       cmd->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
       cmd->add_option("--robot", args->robot, "robot driver, udp://A.B.C.D:PORT")->required();
       cmd->add_option("--input", args->input,
                       "operator: 'sim' (simulated) or 'evdev:/dev/input/eventN' (a real device)");
       cmd->add_option("--map", args->map, "evdev mapping file (with --input evdev:...)");
       cmd->add_option("--duration", args->duration_s,
                       "run at most S seconds (default: the scenario's trial.time_limit_s)");
       cmd->add_option("--seed", args->seed, "root seed (default: the scenario's trial.seed)");
       cmd->add_option("--out", args->out, "output folder (default: out/<scenario name>-hil)");
       cmd->add_option("--set", args->sets, "override a scenario value: key.path=value")
           ->take_all();
       cmd->add_flag("--realtime", args->realtime,
                     "ask for SCHED_FIFO and locked memory (best effort)");
       cmd->add_flag("--quiet", args->quiet, "print nothing unless the run ended by a fault");
       cmd->callback([args, exit_code] { hil(*args, exit_code); });
     }});

}  // namespace
