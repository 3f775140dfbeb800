#pragma once

#include <memory>
#include <string>

namespace telos::hardware::ros {

struct RosNodeOptions {
  std::string name = "telos";  ///< node name; made unique (anonymous) at init
  /// Threads of the `AsyncSpinner` that runs subscriber callbacks.
  int spinner_threads = 1;
  /// How often the master is checked while the node lives, s.
  double master_check_period_s = 0.2;
};

/// The process's one ROS node: `ros::init` (once, with no SIGINT handler and no /rosout), an
/// `AsyncSpinner`, and a watch on the master. The master URI comes from the environment
/// (`ROS_MASTER_URI`, `ROS_IP` / `ROS_HOSTNAME`) as for any ROS node. Links and inputs share it
/// through `acquire`; it shuts ROS down when the last holder lets go. Thread-safe.
class RosNode {
 public:
  /// The node, initialising ROS on first use. Throws `telos::InputError` naming the master URI
  /// when no master answers, or when ROS was already shut down in this process (ROS 1 cannot
  /// initialise twice).
  [[nodiscard]] static std::shared_ptr<RosNode> acquire(const RosNodeOptions& options = {});
  ~RosNode();
  RosNode(const RosNode&) = delete;
  RosNode& operator=(const RosNode&) = delete;

  /// The master URI in use, e.g. "http://127.0.0.1:11311".
  [[nodiscard]] std::string master_uri() const;
  /// False once a periodic check found the master gone (it stays false: a node cannot trust a
  /// restarted master's graph).
  [[nodiscard]] bool master_alive() const;
  /// The node's full name, e.g. "/telos_12345_1700000000".
  [[nodiscard]] std::string name() const;

  struct Impl;

 private:
  explicit RosNode(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// True when a ROS master answers at the environment's URI within about a second (for tools
/// that want to say so before anything starts). Does not initialise a node.
[[nodiscard]] bool ros_master_reachable();

}  // namespace telos::hardware::ros
