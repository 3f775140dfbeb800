#include "telos/hardware/ros/ros_node.hpp"

#include <ros/master.h>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "telos/core/input_error.hpp"

namespace telos::hardware::ros {

struct RosNode::Impl {
  RosNodeOptions options;
  std::unique_ptr<::ros::NodeHandle> handle;  // keeps the node started
  std::unique_ptr<::ros::AsyncSpinner> spinner;
  std::atomic<bool> master_alive{true};
  std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  std::thread watch;

  void watch_master() {
    std::unique_lock lock(mutex);
    const auto period = std::chrono::duration<double>(options.master_check_period_s);
    while (!stopping) {
      wake.wait_for(lock, period, [this] { return stopping; });
      if (stopping) break;
      lock.unlock();
      const bool alive = ::ros::master::check();
      lock.lock();
      if (!alive) master_alive = false;
    }
  }
};

namespace {

std::mutex g_mutex;
std::weak_ptr<RosNode> g_node;
bool g_shut_down = false;

// ros::init reads the master URI from the environment; it does not start the node (the first
// NodeHandle does). @pre g_mutex held.
void ensure_initialised(const std::string& name) {
  if (::ros::isInitialized()) return;
  ::ros::M_string remappings;
  ::ros::init(remappings, name,
              ::ros::init_options::NoSigintHandler | ::ros::init_options::AnonymousName |
                  ::ros::init_options::NoRosout);
  // Master calls give up instead of retrying forever when the master is gone.
  ::ros::master::setRetryTimeout(::ros::WallDuration(1.0));
}

}  // namespace

bool ros_master_reachable() {
  std::lock_guard lock(g_mutex);
  ensure_initialised("telos");
  return ::ros::master::check();
}

std::shared_ptr<RosNode> RosNode::acquire(const RosNodeOptions& options) {
  std::lock_guard lock(g_mutex);
  if (auto node = g_node.lock()) return node;
  if (g_shut_down) {
    throw InputError(InputLocation("ros"),
                     "ROS was shut down in this process and cannot be initialised again");
  }
  ensure_initialised(options.name);
  if (!::ros::master::check()) {
    throw InputError(InputLocation(::ros::master::getURI()),
                     "no ROS master answers (start roscore, or set ROS_MASTER_URI)");
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->handle = std::make_unique<::ros::NodeHandle>();
  impl->spinner = std::make_unique<::ros::AsyncSpinner>(std::max(1, options.spinner_threads));
  impl->spinner->start();
  Impl* raw = impl.get();
  impl->watch = std::thread([raw] { raw->watch_master(); });
  std::shared_ptr<RosNode> node(new RosNode(std::move(impl)));
  g_node = node;
  return node;
}

RosNode::RosNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

RosNode::~RosNode() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  impl_->watch.join();
  impl_->spinner->stop();
  impl_->handle.reset();
  std::lock_guard lock(g_mutex);
  ::ros::shutdown();
  g_shut_down = true;
}

std::string RosNode::master_uri() const { return ::ros::master::getURI(); }

bool RosNode::master_alive() const { return impl_->master_alive; }

std::string RosNode::name() const { return ::ros::this_node::getName(); }

}  // namespace telos::hardware::ros
