// telos-fake-kinova-driver: a stand-in for the kinova-ros driver, for tests and the round-trip
// benchmark. A real ROS node on the master of the environment: it subscribes to
// <prefix>/in/joint_velocity (kinova_msgs/JointVelocity, deg/s) and <prefix>/in/cartesian_velocity
// (kinova_msgs/PoseVelocity), integrates the project's MICO model (MicoPlant) at 100 Hz with a
// 2-tick watchdog like the arm's, and publishes <prefix>/out/joint_state (sensor_msgs/JointState,
// rad) and <prefix>/out/finger_position at --rate-hz. Faults on request: stop publishing, die,
// timed from the first command received (so that a slow client start does not matter).
// --realtime asks for SCHED_FIFO, as the tests do so that other load cannot slow the arm down.
//
// stdout: a first line {"event":"ready",...} once its topics are set up, {"event":"commanded"}
// when the first command arrives, and at exit one JSON line {"event":"exit",...} with its
// counters and the last command it received.
#include <kinova_msgs/FingerPosition.h>
#include <kinova_msgs/JointVelocity.h>
#include <kinova_msgs/PoseVelocity.h>
#include <ros/ros.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "telos/hardware/mico_plant.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/hardware/ros/message_allocator.hpp"

namespace {

namespace hw = telos::hardware;

std::atomic<bool> g_signalled{false};
extern "C" void on_signal(int /*sig*/) { g_signalled.store(true); }

constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Options {
  std::string prefix = "/m1n6s200_driver";
  double rate_hz = 10.0;                // joint-state feedback rate (kinova-ros: 10 Hz default)
  double stop_publishing_after_s = -1;  // after the first command: silent, still subscribed
  double die_after_s = -1;              // after the first command: exit at once with code 3
  double max_s = 60;
  int watchdog_ticks = 2;
  bool echo = false;      // benchmark: answer each joint command at once, effort[0] = its joint7
  bool realtime = false;  // SCHED_FIFO and locked memory, as a real driver's control loop has
};

struct Received {
  bool joint = true;
  std::array<double, 7> values{};  // deg/s (joint) or m/s, rad/s (Cartesian)
};

class FakeDriver {
 public:
  explicit FakeDriver(const Options& o) : o_(o), nh_(o.prefix) {
    const std::string robot = robot_name(o.prefix);
    for (int i = 1; i <= 6; ++i) names_.push_back(robot + "_joint_" + std::to_string(i));
    names_.push_back(robot + "_joint_finger_1");
    names_.push_back(robot + "_joint_finger_2");
    state_pub_ = nh_.advertise<telos::hardware::ros::JointStateMessage>("out/joint_state", 4);
    finger_pub_ = nh_.advertise<kinova_msgs::FingerPosition>("out/finger_position", 4);
    const auto hints = ros::TransportHints().tcpNoDelay();
    joint_sub_ = nh_.subscribe("in/joint_velocity", 16, &FakeDriver::on_joint, this, hints);
    cart_sub_ = nh_.subscribe("in/cartesian_velocity", 16, &FakeDriver::on_cartesian, this, hints);
  }

  int run() {
    std::printf("%s\n",
                nlohmann::json{
                    {"event", "ready"}, {"prefix", o_.prefix}, {"node", ros::this_node::getName()}}
                    .dump()
                    .c_str());
    std::fflush(stdout);
    std::int64_t first_command_tick = -1;
    hw::Pacer pacer(
        hw::PacerOptions{.dt_s = kDt, .overrun_threshold_s = 0.002, .max_ticks_behind = 1'000'000});
    const auto publish_every =
        std::max<std::int64_t>(1, std::llround(1.0 / (kDt * std::max(o_.rate_hz, 1e-3))));
    std::string reason = "max-s";
    for (std::int64_t tick = 0;; ++tick) {
      pacer.next();
      const double t = static_cast<double>(tick) * kDt;
      if (g_signalled.load()) {
        reason = "signal";
        break;
      }
      if (t >= o_.max_s) break;
      const bool commanded = step();
      if (commanded && first_command_tick < 0) {
        first_command_tick = tick;
        std::printf("%s\n", nlohmann::json{{"event", "commanded"}, {"t_s", t}}.dump().c_str());
        std::fflush(stdout);
      }
      // Fault times count from the first command.
      const double tc =
          first_command_tick < 0 ? -1.0 : static_cast<double>(tick - first_command_tick) * kDt;
      if (o_.die_after_s >= 0 && tc >= o_.die_after_s) {
        std::printf("%s\n", nlohmann::json{{"event", "die"}, {"t_s", t}}.dump().c_str());
        std::fflush(stdout);
        ::_exit(3);
      }
      const bool silent = o_.stop_publishing_after_s >= 0 && tc >= o_.stop_publishing_after_s;
      if (!silent && !o_.echo && tick % publish_every == 0) publish_state(-1.0);
    }
    print_exit(reason);
    return 0;
  }

 private:
  static constexpr double kDt = 0.01;

  static std::string robot_name(std::string p) {
    while (!p.empty() && p.front() == '/') p.erase(0, 1);
    const std::string suffix = "_driver";
    if (p.size() > suffix.size() && p.ends_with(suffix)) p.resize(p.size() - suffix.size());
    return p;
  }

  void on_joint(const kinova_msgs::JointVelocity::ConstPtr& m) {
    std::lock_guard lock(mutex_);
    newest_ = Received{
        true, {m->joint1, m->joint2, m->joint3, m->joint4, m->joint5, m->joint6, m->joint7}};
    ++fresh_;
    ++joint_commands_;
    last_ = newest_;
    if (o_.echo) publish_state(m->joint7);
  }

  void on_cartesian(const kinova_msgs::PoseVelocity::ConstPtr& m) {
    std::lock_guard lock(mutex_);
    newest_ = Received{false,
                       {m->twist_linear_x, m->twist_linear_y, m->twist_linear_z, m->twist_angular_x,
                        m->twist_angular_y, m->twist_angular_z, 0.0}};
    ++fresh_;
    ++cartesian_commands_;
    last_ = newest_;
  }

  // One 100 Hz tick of the arm: the newest command, held for at most `watchdog_ticks`. True once
  // any command has arrived.
  bool step() {
    std::lock_guard lock(mutex_);
    if (fresh_ > 0) {
      fresh_ = 0;
      active_ = newest_;
      since_command_ = 0;
    } else {
      ++since_command_;
    }
    hw::JointArray qd{};
    if (since_command_ < o_.watchdog_ticks) {
      if (active_.joint) {
        for (std::size_t i = 0; i < 6; ++i) qd[i] = active_.values[i] * kDegToRad;
      } else {
        hw::JointArray twist{};
        for (std::size_t i = 0; i < 6; ++i) twist[i] = active_.values[i];
        qd = plant_.resolve_twist(q_, twist, kDt).value_or(hw::JointArray{});
      }
    } else if (since_command_ == o_.watchdog_ticks) {
      ++watchdog_trips_;
    }
    const hw::PlantStep next = plant_.step(q_, 0.0, qd, 0.0, kDt);
    q_ = next.q;
    qd_ = next.qd;
    bool moving = false;
    for (double v : qd_) moving = moving || v != 0.0;
    if (moving) ++ticks_moving_;
    return joint_commands_ + cartesian_commands_ > 0;
  }

  // @pre mutex_ held, or called from the tick loop (takes it).
  void publish_state(double echo_id) {
    telos::hardware::ros::JointStateMessage js;
    js.header.stamp = ros::Time::now();
    js.name.reserve(names_.size());
    for (const auto& n : names_) js.name.emplace_back(n.begin(), n.end());
    if (echo_id < 0) {
      std::lock_guard lock(mutex_);
      fill(js);
    } else {
      fill(js);
      js.effort.assign(1, echo_id);
    }
    state_pub_.publish(js);
    kinova_msgs::FingerPosition f;  // the fingers stay open (no finger command on this topic)
    finger_pub_.publish(f);
    ++states_published_;
  }

  void fill(telos::hardware::ros::JointStateMessage& js) const {
    js.position.assign(8, 0.0);
    js.velocity.assign(8, 0.0);
    for (std::size_t i = 0; i < 6; ++i) {
      js.position[i] = q_[i];
      js.velocity[i] = qd_[i];
    }
  }

  void print_exit(const std::string& reason) {
    std::lock_guard lock(mutex_);
    bool zero = true;
    for (double v : last_.values) zero = zero && v == 0.0;
    nlohmann::json j{
        {"event", "exit"},
        {"reason", reason},
        {"joint_commands", joint_commands_},
        {"cartesian_commands", cartesian_commands_},
        {"last_command_kind", last_.joint ? "joint" : "cartesian"},
        {"last_command", std::vector<double>(last_.values.begin(), last_.values.end())},
        {"last_command_zero", zero && (joint_commands_ + cartesian_commands_) > 0},
        {"states_published", states_published_},
        {"watchdog_trips", watchdog_trips_},
        {"ticks_moving", ticks_moving_},
        {"q", std::vector<double>(q_.begin(), q_.end())}};
    std::printf("%s\n", j.dump().c_str());
    std::fflush(stdout);
  }

  Options o_;
  ros::NodeHandle nh_;
  ros::Publisher state_pub_, finger_pub_;
  ros::Subscriber joint_sub_, cart_sub_;
  std::vector<std::string> names_;
  hw::MicoPlant plant_;
  std::mutex mutex_;
  Received newest_, active_, last_;
  int fresh_ = 0;
  int since_command_ = 1'000'000;
  hw::JointArray q_ = {4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233};  // Kinova home
  hw::JointArray qd_{};
  std::uint64_t joint_commands_ = 0, cartesian_commands_ = 0, states_published_ = 0;
  std::uint64_t watchdog_trips_ = 0, ticks_moving_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"stand-in kinova-ros driver over ROS 1 (tests, benchmark)"};
  app.add_option("--prefix", o.prefix, "driver namespace");
  app.add_option("--rate-hz", o.rate_hz, "joint_state publish rate (feedback_publish_rate)");
  app.add_option("--stop-publishing-after-s", o.stop_publishing_after_s,
                 "go silent S s after the first command");
  app.add_option("--die-after-s", o.die_after_s,
                 "exit at once (code 3) S s after the first command");
  app.add_option("--max-s", o.max_s, "exit after S s");
  app.add_option("--watchdog-ticks", o.watchdog_ticks,
                 "stop after this many ticks without command");
  app.add_flag("--echo", o.echo, "answer each joint command at once (round-trip benchmark)");
  app.add_flag("--realtime", o.realtime,
               "ask for SCHED_FIFO and locked memory (best effort), so that a loaded machine does "
               "not make the 100 Hz arm lose ticks");
  CLI11_PARSE(app, argc, argv);
  if (o.realtime) {
    // Before ros::init: the ROS threads inherit the policy.
    const auto rt = hw::request_realtime();
    if (!rt.message.empty()) std::fprintf(stderr, "fake kinova driver: %s\n", rt.message.c_str());
  }
  ros::init(argc, argv, "fake_kinova_driver",
            ros::init_options::AnonymousName | ros::init_options::NoSigintHandler |
                ros::init_options::NoRosout);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  if (!ros::master::check()) {
    std::fprintf(stderr, "fake kinova driver: no ROS master at %s\n",
                 ros::master::getURI().c_str());
    return 2;
  }
  int code = 0;
  {
    FakeDriver driver(o);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    code = driver.run();
    spinner.stop();
  }
  ros::shutdown();
  return code;
}
