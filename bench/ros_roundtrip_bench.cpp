// Command-to-state round trip through a ROS master on loopback: kinova_msgs/JointVelocity
// published at 100 Hz to telos-fake-kinova-driver --echo, which answers each command at once
// with a sensor_msgs/JointState carrying the command's number; the time from publishing to the
// answer's callback is the round trip. Reports p50, p99, max and mean (µs) and the losses
// (commands never answered within 0.5 s of the end).
//
//     ROS_MASTER_URI=http://127.0.0.1:PORT build/release/bench/ros_roundtrip_bench [--duration 60]
#include <kinova_msgs/JointVelocity.h>
#include <ros/ros.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "hardware/child_process.hpp"
#include "telos/core/input_error.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/ros/message_allocator.hpp"
#include "telos/hardware/ros/ros_node.hpp"

namespace {

namespace hr = telos::hardware::ros;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Probe {
  std::vector<std::int64_t> sent_ns;  // by command number
  std::vector<std::int64_t> rtt_ns;   // by command number, −1: not answered
  std::mutex mutex;
  std::uint64_t answers = 0;
  std::uint64_t late_or_unknown = 0;

  void on_state(const hr::JointStateMessage::ConstPtr& msg) {
    const std::int64_t t = now_ns();
    std::lock_guard lock(mutex);
    if (msg->effort.empty()) return;
    const double id = msg->effort[0];
    if (!(id >= 0) || id >= static_cast<double>(sent_ns.size())) {
      ++late_or_unknown;
      return;
    }
    const auto i = static_cast<std::size_t>(id);
    if (rtt_ns[i] < 0 && sent_ns[i] > 0) {
      rtt_ns[i] = t - sent_ns[i];
      ++answers;
    }
  }
};

double percentile(std::vector<std::int64_t> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return 1e-3 * static_cast<double>(v[std::min(i, v.size() - 1)]);
}

}  // namespace

int main(int argc, char** argv) {
  double duration_s = 60.0;
  double rate_hz = 100.0;
  CLI::App app{"ROS 1 command-to-state round trip through the master on loopback"};
  app.add_option("--duration", duration_s, "seconds of commands (default 60)");
  app.add_option("--rate-hz", rate_hz, "command rate (default 100)");
  CLI11_PARSE(app, argc, argv);
  if (!(duration_s > 0) || !(rate_hz > 0) || duration_s * rate_hz > 1e7) {
    std::fprintf(stderr, "ros_roundtrip_bench: expected --duration > 0 and --rate-hz > 0\n");
    return 2;
  }
  std::shared_ptr<hr::RosNode> node;
  try {
    node = hr::RosNode::acquire({.name = "ros_roundtrip_bench"});
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "ros_roundtrip_bench: %s\n", e.what());
    return 1;
  }
  const std::string prefix = "/telos_bench_" + std::to_string(::getpid()) + "_driver";
  telos::hardware::testing::ChildProcess driver(
      TELOS_FAKE_KINOVA_DRIVER,
      {"--prefix", prefix, "--echo", "--max-s", std::to_string(duration_s + 30)});
  const auto ready = driver.read_line(20.0);
  if (!ready || ready->find("ready") == std::string::npos) {
    std::fprintf(stderr, "ros_roundtrip_bench: the echo driver did not start\n");
    return 1;
  }
  const auto n = static_cast<std::size_t>(std::llround(duration_s * rate_hz));
  Probe probe;
  probe.sent_ns.assign(n, 0);
  probe.rtt_ns.assign(n, -1);
  ros::NodeHandle nh(prefix);
  ros::Publisher pub = nh.advertise<kinova_msgs::JointVelocity>("in/joint_velocity", 16);
  ros::Subscriber sub = nh.subscribe("out/joint_state", 64, &Probe::on_state, &probe,
                                     ros::TransportHints().tcpNoDelay());
  const std::int64_t until = now_ns() + 20'000'000'000;
  while (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0) {
    if (now_ns() > until) {
      std::fprintf(stderr, "ros_roundtrip_bench: the echo driver did not connect\n");
      return 1;
    }
    ::usleep(5000);
  }
  ::usleep(200'000);  // both connections established both ways
  telos::hardware::Pacer pacer(telos::hardware::PacerOptions{
      .dt_s = 1.0 / rate_hz, .overrun_threshold_s = 0.001, .max_ticks_behind = 1'000'000});
  kinova_msgs::JointVelocity cmd;
  for (std::size_t i = 0; i < n; ++i) {
    pacer.next();
    cmd.joint7 = static_cast<float>(i);  // exact up to 2^24 commands
    {
      std::lock_guard lock(probe.mutex);
      probe.sent_ns[i] = now_ns();
    }
    pub.publish(cmd);
  }
  ::usleep(500'000);
  std::vector<std::int64_t> rtts;
  std::uint64_t unknown = 0;
  {
    std::lock_guard lock(probe.mutex);
    for (std::int64_t r : probe.rtt_ns) {
      if (r >= 0) rtts.push_back(r);
    }
    unknown = probe.late_or_unknown;
  }
  driver.signal(SIGTERM);
  (void)driver.wait(5.0);
  const auto timing = pacer.report();
  double mean = 0.0;
  for (std::int64_t r : rtts) mean += 1e-3 * static_cast<double>(r);
  if (!rtts.empty()) mean /= static_cast<double>(rtts.size());
  std::printf(
      "ROS round trip, %zu commands at %.0f Hz through %s: p50 %.0f us, p99 %.0f us, max %.0f us, "
      "mean %.0f us; losses %zu; pacer overruns %lld\n",
      n, rate_hz, node->master_uri().c_str(), percentile(rtts, 0.5), percentile(rtts, 0.99),
      percentile(rtts, 1.0), mean, n - rtts.size(), static_cast<long long>(timing.overruns));
  std::printf(
      "{\"commands\":%zu,\"answered\":%zu,\"losses\":%zu,\"unknown\":%llu,\"p50_us\":%.1f,"
      "\"p99_us\":%.1f,\"max_us\":%.1f,\"mean_us\":%.1f}\n",
      n, rtts.size(), n - rtts.size(), static_cast<unsigned long long>(unknown),
      percentile(rtts, 0.5), percentile(rtts, 0.99), percentile(rtts, 1.0), mean);
  return 0;
}
