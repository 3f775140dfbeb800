// telos-fake-arm: a stand-in robot driver. It binds 127.0.0.1 only, takes telos command packets,
// applies them to a kinematic MICO at its own 100 Hz (watchdog, limits, joint limits) and answers
// with state packets, optionally impairing either direction (loss, latency, jitter, duplication,
// reordering, corruption), stalling or dying on request. At exit it prints its counters as one
// JSON line on stdout; the first stdout line says which port it listens on.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/fault_injector.hpp"
#include "telos/hardware/mico_plant.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/realtime.hpp"

namespace {

using telos::hardware::ArmDriver;
using telos::hardware::FaultCounters;
using telos::hardware::FaultInjector;
using telos::hardware::FaultOptions;

std::atomic<bool> g_signalled{false};
extern "C" void on_signal(int /*sig*/) { g_signalled.store(true); }

struct Options {
  int port = 0;
  double loss = 0, duplicate = 0, reorder = 0, corrupt = 0;
  double latency_ms = 0, jitter_ms = 0;
  double spike_every_s = 0, spike_s = 0;
  double stall_after_s = -1, stall_s = 0;
  double die_after_s = -1;
  double max_s = 60;
  std::uint64_t seed = 1;
  std::string log;
  std::string faults_on = "both";
  int watchdog_ticks = 2;
  double dt_ms = 10;
  bool realtime = false;
  std::vector<double> start_joints;  ///< empty: Kinova's home pose
};

nlohmann::json fault_json(const FaultCounters& c) {
  return {{"offered", c.offered},     {"lost", c.lost},           {"duplicated", c.duplicated},
          {"reordered", c.reordered}, {"corrupted", c.corrupted}, {"delayed", c.delayed},
          {"delivered", c.delivered}};
}

nlohmann::json array_json(const std::array<double, 6>& a) {
  return nlohmann::json(std::vector<double>(a.begin(), a.end()));
}

class FakeArm {
 public:
  explicit FakeArm(const Options& o)
      : o_(o),
        driver_(driver_options(o, plant_)),
        commands_(faults(o, "commands"),
                  telos::RandomStream::derive(o.seed, "fake-arm/commands", 0)),
        states_(faults(o, "states"), telos::RandomStream::derive(o.seed, "fake-arm/states", 0)) {}

  int run() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) return fail(std::string("socket: ") + std::strerror(errno));
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_port = htons(static_cast<std::uint16_t>(o_.port));
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only, never another interface
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      return fail("bind 127.0.0.1:" + std::to_string(o_.port) + ": " + std::strerror(errno));
    }
    socklen_t len = sizeof local;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
    std::printf("{\"event\":\"listening\",\"port\":%u}\n", ntohs(local.sin_port));
    std::fflush(stdout);
    if (!o_.log.empty()) {
      log_.open(o_.log);
      log_ << "t_s,tick,fresh,ticks_since_command,watchdog,status,command_sequence,"
              "qd1,qd2,qd3,qd4,qd5,qd6,q1,q2,q3,q4,q5,q6,gripper\n";
    }

    if (o_.realtime) {
      const auto rt = telos::hardware::request_realtime();
      if (!rt.message.empty()) std::fprintf(stderr, "telos-fake-arm: %s\n", rt.message.c_str());
    }
    telos::hardware::PacerOptions po;
    po.dt_s = o_.dt_ms * 1e-3;
    po.max_ticks_behind = std::int64_t{1} << 40;  // a simulator: it never gives up on itself
    telos::hardware::Pacer pacer(po);
    auto& clock = telos::hardware::monotonic_clock();
    const std::int64_t start_ns = clock.now_ns();
    std::string reason = "max-s";
    while (true) {
      const telos::hardware::TickSlot slot = pacer.next();
      const std::int64_t now_ns = clock.now_ns();
      const double t = static_cast<double>(now_ns - start_ns) * 1e-9;
      if (g_signalled.load()) {
        reason = "signal";
        break;
      }
      if (t >= o_.max_s) break;
      if (o_.die_after_s >= 0 && t >= o_.die_after_s) {
        print_exit("died", slot.tick);
        std::_Exit(3);  // like a crash: no cleanup beyond what the kernel does
      }
      if (o_.stall_after_s >= 0 && t >= o_.stall_after_s && t < o_.stall_after_s + o_.stall_s) {
        ++stalled_ticks_;  // frozen: reads nothing, moves nothing, says nothing
        continue;
      }
      receive_all(now_ns);
      commands_.deliver_due(now_ns, [&](std::span<const std::uint8_t> d) { driver_.receive(d); });
      const std::uint64_t applied_before = driver_.counters().applied;
      driver_.step();
      const bool fresh = driver_.counters().applied != applied_before;
      if (peer_) {
        const telos::hardware::StateBytes bytes =
            telos::hardware::encode_state(driver_.make_state());
        states_.push(bytes, now_ns);
      }
      states_.deliver_due(now_ns, [&](std::span<const std::uint8_t> d) { send_state(d); });
      if (log_.is_open()) write_log(t, slot.tick, fresh);
    }
    print_exit(reason, -1);
    ::close(fd_);
    return 0;
  }

 private:
  static telos::hardware::ArmDriverOptions driver_options(const Options& o,
                                                          const telos::hardware::MicoPlant& plant) {
    telos::hardware::ArmDriverOptions d;
    d.plant = &plant;
    d.dt_s = o.dt_ms * 1e-3;
    d.watchdog_ticks = o.watchdog_ticks;
    if (!o.start_joints.empty()) std::copy_n(o.start_joints.begin(), 6, d.initial_joints.begin());
    return d;
  }
  static FaultOptions faults(const Options& o, const std::string& direction) {
    if (o.faults_on != "both" && o.faults_on != direction) return {};
    FaultOptions f;
    f.loss = o.loss;
    f.duplicate = o.duplicate;
    f.reorder = o.reorder;
    f.corrupt = o.corrupt;
    f.latency_s = o.latency_ms * 1e-3;
    f.jitter_s = o.jitter_ms * 1e-3;
    f.spike_period_s = o.spike_every_s;
    f.spike_length_s = o.spike_s;
    return f;
  }

  int fail(const std::string& why) {
    std::fprintf(stderr, "telos-fake-arm: %s\n", why.c_str());
    return 1;
  }

  void receive_all(std::int64_t now_ns) {
    std::array<std::uint8_t, telos::hardware::kMaxPacketSize + 1> buffer{};
    for (int i = 0; i < 4096; ++i) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) {
        if (errno == EINTR) continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) ++receive_errors_;
        break;
      }
      if (from.sin_addr.s_addr != htonl(INADDR_LOOPBACK)) {
        ++foreign_;
        continue;
      }
      peer_ = from;  // state goes back to whoever last sent a datagram
      const std::size_t size = std::min(static_cast<std::size_t>(n), buffer.size());
      commands_.push(std::span<const std::uint8_t>(buffer.data(), size), now_ns);
    }
  }

  void send_state(std::span<const std::uint8_t> d) {
    const ssize_t n = ::sendto(fd_, d.data(), d.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                               reinterpret_cast<const sockaddr*>(&*peer_), sizeof *peer_);
    if (n == static_cast<ssize_t>(d.size())) {
      ++states_sent_;
    } else {
      ++send_errors_;
    }
  }

  void write_log(double t, std::int64_t tick, bool fresh) {
    const auto& qd = driver_.applied_velocity();
    const auto& q = driver_.joints();
    log_ << t << ',' << tick << ',' << (fresh ? 1 : 0) << ',' << driver_.ticks_since_command()
         << ',' << (driver_.watchdog_active() ? 1 : 0) << ',' << driver_.status() << ','
         << (driver_.active_command() ? driver_.active_command()->sequence : 0);
    for (const double v : qd) log_ << ',' << v;
    for (const double v : q) log_ << ',' << v;
    log_ << ',' << driver_.gripper() << '\n';
  }

  void print_exit(const std::string& reason, std::int64_t tick) {
    const telos::hardware::DriverCounters& c = driver_.counters();
    const telos::hardware::ReceiveCounters& r = c.commands;
    nlohmann::json j;
    j["event"] = "exit";
    j["reason"] = reason;
    j["tick"] = tick;
    j["driver"] = {
        {"ticks", c.ticks},
        {"datagrams", r.datagrams},
        {"accepted", r.accepted},
        {"malformed", r.malformed_total},
        {"duplicates", r.duplicates},
        {"out_of_order", r.out_of_order},
        {"lost", r.lost},
        {"applied", c.applied},
        {"superseded", c.superseded},
        {"watchdog_trips", c.watchdog_trips},
        {"ticks_watchdog", c.ticks_watchdog},
        {"ticks_moving", c.ticks_moving},
        {"max_stale_motion_ticks", c.max_stale_motion_ticks},
        {"clamped", c.clamped},
        {"unsupported", c.unsupported},
        {"stop_commands", c.stop_commands},
        {"non_finite",
         r.malformed[static_cast<std::size_t>(telos::hardware::PacketError::kNonFinite)]}};
    j["injected"] = {{"commands", fault_json(commands_.counters())},
                     {"states", fault_json(states_.counters())}};
    j["in_flight"] = {{"commands", commands_.pending()}, {"states", states_.pending()}};
    j["states_sent"] = states_sent_;
    j["send_errors"] = send_errors_;
    j["receive_errors"] = receive_errors_;
    j["foreign"] = foreign_;
    j["stalled_ticks"] = stalled_ticks_;
    j["final"] = {{"joints", array_json(driver_.joints())},
                  {"velocity", array_json(driver_.applied_velocity())},
                  {"gripper", driver_.gripper()},
                  {"watchdog", driver_.watchdog_active()},
                  {"ticks_since_command", driver_.ticks_since_command()}};
    std::printf("%s\n", j.dump().c_str());
    std::fflush(stdout);
    if (log_.is_open()) log_.flush();
  }

  Options o_;
  telos::hardware::MicoPlant plant_;  // declared before the driver, which points to it
  ArmDriver driver_;
  FaultInjector commands_;
  FaultInjector states_;
  int fd_ = -1;
  std::optional<sockaddr_in> peer_;
  std::ofstream log_;
  std::uint64_t states_sent_ = 0;
  std::uint64_t send_errors_ = 0;
  std::uint64_t receive_errors_ = 0;
  std::uint64_t foreign_ = 0;
  std::int64_t stalled_ticks_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"telos-fake-arm: a simulated MICO driver speaking the telos protocol on 127.0.0.1"};
  Options o;
  app.add_option("--port", o.port, "UDP port on 127.0.0.1 (0: any free port)")
      ->required()
      ->check(CLI::Range(0, 65535));
  app.add_option("--loss", o.loss, "probability a packet is dropped")->check(CLI::Range(0.0, 1.0));
  app.add_option("--latency-ms", o.latency_ms, "added one-way delay, ms")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--jitter-ms", o.jitter_ms, "delay varies by up to ± this, ms")
      ->check(CLI::Range(0.0, 10000.0));
  app.add_option("--spike-every-s", o.spike_every_s,
                 "latency only in spikes: one every S s (0: always)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--spike-s", o.spike_s, "how long each latency spike lasts, s")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--duplicate", o.duplicate, "probability a packet is delivered twice")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--reorder", o.reorder, "probability a packet is delivered after the next")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--corrupt", o.corrupt, "probability one byte of a packet is changed")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--stall-after-s", o.stall_after_s, "freeze (no I/O, no motion) after S s");
  app.add_option("--stall-s", o.stall_s, "how long the freeze lasts, s")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--die-after-s", o.die_after_s, "exit abruptly (code 3) after S s");
  app.add_option("--max-s", o.max_s, "exit by itself after S s")->check(CLI::Range(0.0, 86400.0));
  app.add_option("--seed", o.seed, "seed of the fault injection");
  app.add_option("--log", o.log, "CSV log, one row per driver tick");
  app.add_option("--faults-on", o.faults_on, "which direction is impaired")
      ->check(CLI::IsMember({"both", "commands", "states"}));
  app.add_option("--watchdog-ticks", o.watchdog_ticks, "stop when no valid command for N ticks")
      ->check(CLI::Range(1, 1000));
  app.add_option("--dt-ms", o.dt_ms, "driver tick, ms")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--start-joints", o.start_joints, "the arm's joints at start, 6 values in rad")
      ->expected(6);
  app.add_flag("--realtime", o.realtime, "ask for SCHED_FIFO and locked memory (best effort)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  try {
    FakeArm arm(o);
    return arm.run();
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "telos-fake-arm: %s\n", e.what());
    return 2;
  }
}
