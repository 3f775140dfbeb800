// telos-joy-replay: publishes a recorded sensor_msgs/Joy stream on a topic at its recorded
// times, the way joy_node would. It waits (at most --wait-s) for a subscriber, replays every
// row, then exits. File format, one message per line ('#' starts a comment):
//
//     T_S AXIS0 AXIS1 ... | BUTTON0 BUTTON1 ...
//
// T_S is the time in seconds from the start of the replay (non-decreasing).
#include <ros/ros.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "telos/hardware/ros/message_allocator.hpp"

namespace {

struct Row {
  double t_s = 0.0;
  std::vector<float> axes;
  std::vector<std::int32_t> buttons;
};

std::vector<Row> read_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<Row> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream s(line);
    Row r;
    if (!(s >> r.t_s)) continue;
    std::string tok;
    bool buttons = false;
    while (s >> tok) {
      if (tok == "|") {
        buttons = true;
      } else if (buttons) {
        r.buttons.push_back(std::stoi(tok));
      } else {
        r.axes.push_back(std::stof(tok));
      }
    }
    if (!buttons) throw std::runtime_error(path + ":" + std::to_string(number) + ": no '|'");
    if (!rows.empty() && r.t_s < rows.back().t_s) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": time goes back");
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, topic = "/joy";
  double wait_s = 10.0;
  CLI::App app{"replay a recorded sensor_msgs/Joy stream"};
  app.add_option("file", file, "recording")->required();
  app.add_option("--topic", topic, "topic to publish on");
  app.add_option("--wait-s", wait_s, "wait at most this long for a subscriber");
  CLI11_PARSE(app, argc, argv);
  std::vector<Row> rows;
  try {
    rows = read_rows(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "joy replay: %s\n", e.what());
    return 2;
  }
  ros::init(argc, argv, "joy_replay",
            ros::init_options::AnonymousName | ros::init_options::NoRosout);
  if (!ros::master::check()) {
    std::fprintf(stderr, "joy replay: no ROS master at %s\n", ros::master::getURI().c_str());
    return 2;
  }
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<telos::hardware::ros::JoyMessage>(topic, 16);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (pub.getNumSubscribers() == 0) {
    if (std::chrono::steady_clock::now() > until) {
      std::fprintf(stderr, "joy replay: no subscriber on %s\n", topic.c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::printf("{\"event\":\"replaying\",\"rows\":%zu}\n", rows.size());
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  telos::hardware::ros::JoyMessage msg;
  for (const Row& r : rows) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                              std::chrono::duration<double>(r.t_s)));
    msg.header.stamp = ros::Time::now();
    msg.axes.assign(r.axes.begin(), r.axes.end());
    msg.buttons.assign(r.buttons.begin(), r.buttons.end());
    pub.publish(msg);
  }
  // Let the last messages leave before the publisher goes away.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::printf("{\"event\":\"done\",\"rows\":%zu}\n", rows.size());
  return 0;
}
