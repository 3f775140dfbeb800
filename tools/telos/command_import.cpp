// `telos import rosbag BAG --goals GOALS.yaml --out LOG.csv [--joints TOPIC] [--joy TOPIC
//     --map FILE] [--goal NAME | --goal-topic TOPIC] [--rate HZ]`: a recorded kinova-ros session
// as a `telos infer` log (docs/your-data.md).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "telos/child_process.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/scenarios/inference_section.hpp"
#if TELOS_HAVE_ROS
#include "telos/hardware/ros/rosbag_import.hpp"
#endif

namespace {

struct ImportArgs {
  std::string bag;
  std::string goals;
  std::string out;
  std::string joints;
  std::string joy;
  std::string map;
  std::optional<std::string> goal;
  std::string goal_topic;
  double rate_hz = 10.0;
};

void import_rosbag(const ImportArgs& a) {
  if (a.joy.empty() != a.map.empty()) {
    throw telos::InputError({a.joy.empty() ? "--map" : "--joy"},
                            "--joy TOPIC and --map FILE go together (the mapping reads the topic)");
  }
  if (a.goal && !a.goal_topic.empty()) {
    throw telos::InputError({"--goal"},
                            "give the true goal as --goal NAME or --goal-topic TOPIC, "
                            "not both");
  }
#if TELOS_HAVE_ROS
  telos::hardware::ros::RosbagImportRequest r;
  r.bag = a.bag;
  r.goals = telos::scenarios::load_goal_file(a.goals, {}).goals;
  r.joints_topic = a.joints;
  r.joy_topic = a.joy;
  r.joy_map = a.map;
  r.goal = a.goal;
  r.goal_topic = a.goal_topic;
  r.rate_hz = a.rate_hz;
  const auto log = telos::hardware::ros::import_rosbag(r);
  telos::write_file_atomically(a.out, log.csv);
  std::printf("%zu rows from %zu joint states, %zu joy and %zu goal messages; wrote %s\n", log.rows,
              log.joint_messages, log.joy_messages, log.goal_messages, a.out.c_str());
#else
  // `telos` links no ROS: the importer runs in telos-ros, beside it, when it was built.
  telos::cli::hand_over("telos-ros", a.bag,
                        "this telos was built without the ROS bridge (install "
                        "the ROS packages of tools/setup.sh, then "
                        "configure again)");
#endif
}

const bool import_registered = telos::cli::register_command(
    {"import", 25, [](CLI::App& app, int* /*exit_code*/) {
       auto args = std::make_shared<ImportArgs>();
       auto* cmd = app.add_subcommand("import", "convert a recorded session into a telos log");
       cmd->require_subcommand(1);
       auto* bag = cmd->add_subcommand(
           "rosbag", "a kinova-ros rosbag (joint states, /joy) → a telos infer log (CSV)");
       bag->add_option("bag", args->bag, "the bag file")->required();
       bag->add_option("--goals", args->goals, "goal file (YAML): the goals the log names")
           ->required();
       bag->add_option("--out", args->out, "the log to write (CSV)")->required();
       bag->add_option("--joints", args->joints,
                       "sensor_msgs/JointState topic (default: the one ending in out/joint_state)");
       bag->add_option("--joy", args->joy,
                       "sensor_msgs/Joy topic (default: none; u_h from the arm's own velocity)");
       bag->add_option("--map", args->map, "the /joy mapping file (docs/ros.md), with --joy");
       bag->add_option("--goal", args->goal, "the true goal of the whole session, by name");
       bag->add_option("--goal-topic", args->goal_topic,
                       "std_msgs/String topic naming the true goal as it changes");
       bag->add_option("--rate", args->rate_hz, "rows per second (default 10, the inference rate)");
       bag->callback([args] { import_rosbag(*args); });
     }});

}  // namespace
