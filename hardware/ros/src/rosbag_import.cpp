#include "telos/hardware/ros/rosbag_import.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string_view>

#include "telos/core/data_file.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/hardware/ros/joy_mapping.hpp"
#include "telos/hardware/ros/kinova_units.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/robot/mico_kinematics.hpp"

namespace telos::hardware::ros {

using models::ControlMode;

namespace {

constexpr std::string_view kJointStateType = "sensor_msgs/JointState";
constexpr std::string_view kJoyType = "sensor_msgs/Joy";
constexpr std::string_view kStringType = "std_msgs/String";

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  if (s.empty()) return out;
  for (std::size_t start = 0;;) {
    const std::size_t at = s.find(sep, start);
    out.push_back(s.substr(start, at - start));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
  return out;
}

/// One message as scripts/rosbag_messages.py prints it: kind, topic, record time, fields.
struct BagMessage {
  std::string kind;
  std::string topic;
  std::int64_t t_ns = 0;
  std::vector<std::string> fields;
};

/// The bag's topics and messages, read by Debian's python3-rosbag in a child process.
struct OpenBag {
  std::string name;
  std::map<std::string, std::string> topics;  ///< topic → message type
  std::vector<BagMessage> messages;

  [[noreturn]] void fail(const std::string& what) const { throw InputError({name}, what); }

  std::string topic_list() const {
    std::string s;
    for (const auto& [topic, type] : topics)
      s += (s.empty() ? "" : ", ") + topic + " (" + type + ")";
    return s.empty() ? "none" : s;
  }

  /// `topic` (or, when empty, the one topic of `type` ending in `suffix`), checked to be `type`.
  std::string resolve(const std::string& topic, std::string_view type, std::string_view suffix,
                      const char* option) const {
    if (topic.empty()) {
      std::vector<std::string> found;
      for (const auto& [t, ty] : topics) {
        if (ty == type && t.ends_with(suffix)) found.push_back(t);
      }
      if (found.size() != 1) {
        fail(std::string(found.empty() ? "no" : "more than one") + " " + std::string(type) +
             " topic ending in '" + std::string(suffix) + "'; name one with " + option +
             " (topics: " + topic_list() + ")");
      }
      return found[0];
    }
    const auto it = topics.find(topic);
    if (it == topics.end()) {
      fail(std::string(option) + " " + topic +
           ": no such topic in the bag (topics: " + topic_list() + ")");
    }
    if (it->second != type) {
      fail(std::string(option) + " " + topic + ": expected " + std::string(type) +
           " messages, got " + it->second);
    }
    return topic;
  }
};

/// Runs `argv` with its standard output into `*out`; returns its exit status (−1: not run).
int run_child(const std::vector<std::string>& argv, std::string* out) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    return -1;
  }
  std::array<char, 65536> buf{};
  for (;;) {
    const ssize_t n = ::read(fds[0], buf.data(), buf.size());
    if (n > 0) {
      out->append(buf.data(), static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The bag-reading script: the installed copy, or the source tree's.
std::string messages_script() {
  return data_file("ros/rosbag_messages.py", TELOS_ROSBAG_MESSAGES).string();
}

void open_bag(const std::filesystem::path& path, OpenBag* out) {
  out->name = path.string();
  if (!std::filesystem::is_regular_file(path)) out->fail("cannot read the bag: no such file");
  std::string text;
  const int status = run_child({TELOS_ROSBAG_PYTHON, messages_script(), out->name}, &text);
  for (const std::string_view line : split(text, '\n')) {
    if (line.empty()) continue;
    const auto f = split(line, ',');
    if (f[0] == "error") out->fail(std::string(line.substr(6)));
    if (f[0] == "topic" && f.size() == 3) {
      out->topics[std::string(f[1])] = std::string(f[2]);
      continue;
    }
    std::int64_t t = 0;
    if (f.size() < 3 ||
        std::from_chars(f[2].data(), f[2].data() + f[2].size(), t).ec != std::errc()) {
      out->fail("cannot read the bag: unexpected reader output '" + std::string(line) + "'");
    }
    BagMessage m{std::string(f[0]), std::string(f[1]), t, {}};
    for (std::size_t i = 3; i < f.size(); ++i) m.fields.emplace_back(f[i]);
    out->messages.push_back(std::move(m));
  }
  if (status != 0) {
    out->fail("cannot read the bag: " + messages_script() + " exited with " +
              std::to_string(status) + " (needs python3-rosbag)");
  }
}

/// Visits every message of `topic` with its record time (ns) and its index; fails without one.
template <class F>
std::size_t for_each_message(const OpenBag& b, const std::string& topic, std::size_t fields,
                             F&& f) {
  std::size_t count = 0;
  for (const BagMessage& m : b.messages) {
    if (m.topic != topic) continue;
    if (m.fields.size() != fields) {
      b.fail("topic " + topic + ": message " + std::to_string(count + 1) + ": malformed");
    }
    f(m, count);
    ++count;
  }
  if (count == 0) b.fail("topic " + topic + ": no messages");
  return count;
}

template <class T>
std::vector<T> numbers(const OpenBag& b, const std::string& where, std::string_view list) {
  std::vector<T> out;
  for (const std::string_view v : split(list, ';')) {
    T x{};
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size()) {
      b.fail(where + "expected a number, got '" + std::string(v) + "'");
    }
    out.push_back(x);
  }
  return out;
}

struct Timed {
  std::int64_t t_ns = 0;
  Pose pose;
};

std::vector<Timed> read_poses(const OpenBag& b, const std::string& topic, std::size_t* count) {
  const models::MicoKinematics fk;
  std::vector<Timed> out;
  *count = for_each_message(b, topic, 2, [&](const BagMessage& m, std::size_t i) {
    const std::string where = "topic " + topic + ": message " + std::to_string(i + 1) + ": ";
    const std::vector<std::string_view> names = split(m.fields[0], ';');
    std::string why;
    const auto order = find_arm_joints(names, &why);
    if (!order) b.fail(where + why);
    const auto q = joint_angles_from_driver(numbers<double>(b, where, m.fields[1]), *order);
    if (!q) b.fail(where + "expected six finite joint positions (rad)");
    if (!out.empty() && m.t_ns < out.back().t_ns) b.fail(where + "record time goes backwards");
    Joints joints;
    for (int j = 0; j < 6; ++j) joints[j] = (*q)[static_cast<std::size_t>(j)];
    out.push_back({m.t_ns, fk.end_effector_pose(joints)});
  });
  return out;
}

struct Command {
  std::int64_t t_ns = 0;
  ControlMode mode = ControlMode::kFull;
  Twist twist = Twist::Zero();
};

std::vector<Command> read_commands(const OpenBag& b, const std::string& topic,
                                   const JoyMapping& map, std::size_t* count,
                                   ControlMode* initial_mode) {
  std::unique_ptr<models::ControlInterface> interface;
  if (map.kind == InputDeviceKind::kJoystick) {
    interface = std::make_unique<models::JoystickInterface>();
  } else {
    interface = std::make_unique<models::SipNPuffInterface>();
  }
  models::InterfaceState state = interface->initial_state();
  *initial_mode = interface->active_mode(state);
  std::vector<Command> out;
  *count = for_each_message(b, topic, 2, [&](const BagMessage& m, std::size_t i) {
    const std::string where = "topic " + topic + ": message " + std::to_string(i + 1) + ": ";
    const auto axes = numbers<float>(b, where, m.fields[0]);
    const auto buttons = numbers<std::int32_t>(b, where, m.fields[1]);
    const auto sample = map.map(axes, buttons);
    if (!sample) {
      b.fail(where + "has " + std::to_string(axes.size()) + " axes and " +
             std::to_string(buttons.size()) + " buttons, fewer than the mapping reads");
    }
    models::DeviceSignal s;
    s.axes = {sample->x, sample->y, sample->twist};
    s.button = sample->mode_button;
    s.pressure = sample->pressure;
    const models::InterfaceOutput o = interface->step(s, static_cast<std::int64_t>(i), &state);
    out.push_back({m.t_ns, o.mode, o.twist});
  });
  return out;
}

struct Label {
  std::int64_t t_ns = 0;
  std::string goal;
};

std::vector<Label> read_labels(const OpenBag& b, const std::string& topic,
                               const std::vector<models::Goal>& goals, std::size_t* count) {
  std::vector<Label> out;
  *count = for_each_message(b, topic, 1, [&](const BagMessage& m, std::size_t i) {
    if (!models::find_goal(goals, m.fields[0])) {
      b.fail("topic " + topic + ": message " + std::to_string(i + 1) + ": unknown goal '" +
             m.fields[0] + "'");
    }
    out.push_back({m.t_ns, m.fields[0]});
  });
  return out;
}

/// The index of the newest entry of `v` at or before `t`, or nothing.
template <class T>
std::optional<std::size_t> newest_at(const std::vector<T>& v, std::int64_t t, std::size_t* from) {
  while (*from < v.size() && v[*from].t_ns <= t) ++*from;
  if (*from == 0) return std::nullopt;
  return *from - 1;
}

}  // namespace

namespace {

std::string row_text(double t, const Pose& pose, const Twist& u, ControlMode mode,
                     const std::string* goal) {
  const Quat& q = pose.orientation;
  std::string s = format_double(t);
  for (const double v :
       {pose.position.x(), pose.position.y(), pose.position.z(), q.w(), q.x(), q.y(), q.z()}) {
    s += ',' + format_double(v);
  }
  for (int i = 0; i < 6; ++i) s += ',' + format_double(u[i]);
  s += ',' + std::string(models::control_mode_name(mode));
  if (goal != nullptr) s += ',' + *goal;
  return s + '\n';
}

/// The twist that moves `from` to `to` in `dt_s`: linear by difference, angular as the
/// rotation vector of `to`·`from`⁻¹ over `dt_s` (base frame).
Twist finite_difference(const Pose& from, const Pose& to, double dt_s) {
  Twist u;
  u.head<3>() = (to.position - from.position) / dt_s;
  u.tail<3>() = models::rotation_error(from.orientation, to.orientation) / dt_s;
  return u;
}

}  // namespace

RosbagImport import_rosbag(const RosbagImportRequest& r) {
  if (!(r.rate_hz > 0.0) || !std::isfinite(r.rate_hz)) {
    throw InputError({"--rate"}, "expected a positive rate (Hz), got " + format_double(r.rate_hz));
  }
  if (r.goal && !models::find_goal(r.goals, *r.goal)) {
    throw InputError({"--goal"}, "unknown goal '" + *r.goal + "'");
  }
  OpenBag b;
  open_bag(r.bag, &b);
  RosbagImport out;
  const std::string joints =
      b.resolve(r.joints_topic, kJointStateType, "out/joint_state", "--joints");
  const std::vector<Timed> poses = read_poses(b, joints, &out.joint_messages);
  std::vector<Command> commands;
  ControlMode initial_mode = ControlMode::kFull;
  if (!r.joy_topic.empty()) {
    const JoyMapping map = JoyMapping::load(r.joy_map.string());
    commands = read_commands(b, b.resolve(r.joy_topic, kJoyType, "", "--joy"), map,
                             &out.joy_messages, &initial_mode);
  }
  std::vector<Label> labels;
  if (!r.goal_topic.empty()) {
    labels = read_labels(b, b.resolve(r.goal_topic, kStringType, "", "--goal-topic"), r.goals,
                         &out.goal_messages);
  }
  const std::int64_t start =
      labels.empty() ? poses.front().t_ns : std::max(poses.front().t_ns, labels.front().t_ns);
  const std::int64_t end = poses.back().t_ns;
  const double dt = 1.0 / r.rate_hz;
  // Row times and poses first: without /joy a row's u_h needs the next row's pose.
  std::vector<double> times;
  std::vector<Pose> row_poses;
  std::size_t pose_cursor = 0;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const std::int64_t at = start + std::llround(t * 1e9);
    if (at > end) break;
    times.push_back(t);
    row_poses.push_back(poses[*newest_at(poses, at, &pose_cursor)].pose);
  }
  const bool labelled = r.goal.has_value() || !labels.empty();
  out.csv =
      std::string("t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,mode") + (labelled ? ",goal" : "") + "\n";
  std::size_t command_cursor = 0, label_cursor = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::int64_t at = start + std::llround(times[i] * 1e9);
    ControlMode mode = ControlMode::kFull;
    Twist u = Twist::Zero();
    if (!r.joy_topic.empty()) {
      if (const auto c = newest_at(commands, at, &command_cursor)) {
        mode = commands[*c].mode;
        u = commands[*c].twist;
      } else {
        mode = initial_mode;  // before the first message: the first mode, nothing pressed
      }
    } else if (times.size() > 1) {
      u = i + 1 < times.size() ? finite_difference(row_poses[i], row_poses[i + 1], dt)
                               : finite_difference(row_poses[i - 1], row_poses[i], dt);
    }
    const std::string* goal = r.goal ? &*r.goal : nullptr;
    if (!labels.empty()) goal = &labels[*newest_at(labels, at, &label_cursor)].goal;
    out.csv += row_text(times[i], row_poses[i], u, mode, goal);
  }
  out.rows = times.size();
  return out;
}

}  // namespace telos::hardware::ros
