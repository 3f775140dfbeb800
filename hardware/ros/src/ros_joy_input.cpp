#include "telos/hardware/ros/ros_joy_input.hpp"

#include <ros/ros.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "telos/hardware/ros/message_allocator.hpp"
#include "telos/hardware/ros/ros_node.hpp"

namespace telos::hardware::ros {

struct RosJoyInput::Impl {
  std::string topic;
  JoyMapping mapping;
  std::shared_ptr<RosNode> node;  // first: outlives the subscriber
  std::unique_ptr<::ros::NodeHandle> nh;
  ::ros::Subscriber sub;

  // Shared with the callback, under `mutex`.
  mutable std::mutex mutex;
  InputSample newest;  // presses unused here
  int presses = 0;     // since the previous poll
  bool button_was_down = false;
  std::uint64_t messages = 0;
  std::chrono::steady_clock::time_point newest_at{};
  std::uint64_t stale_polls = 0;
  InputFault fault = InputFault::kNone;
  std::string fault_message;

  // The polling thread's own.
  InputSample current;
  bool had_publisher = false;

  void fail(InputFault f, const std::string& why) {
    if (fault != InputFault::kNone) return;
    fault = f;
    fault_message = topic + ": " + std::string(input_fault_name(f)) + " (" + why + ")";
  }

  void on_joy(const JoyMessage::ConstPtr& msg) {
    std::lock_guard lock(mutex);
    ++messages;
    if (fault != InputFault::kNone) return;
    const auto sample = mapping.map(std::span(msg->axes.data(), msg->axes.size()),
                                    std::span(msg->buttons.data(), msg->buttons.size()));
    if (!sample) {
      fail(InputFault::kReadError, "a message with " + std::to_string(msg->axes.size()) +
                                       " axes and " + std::to_string(msg->buttons.size()) +
                                       " buttons; the mapping reads axis " +
                                       std::to_string(mapping.max_axis_index()) + " and button " +
                                       std::to_string(mapping.max_button_index()));
      return;
    }
    if (sample->mode_button && !button_was_down) ++presses;
    button_was_down = sample->mode_button;
    newest = *sample;
    newest_at = std::chrono::steady_clock::now();
  }
};

RosJoyInput::RosJoyInput(const std::string& topic, JoyMapping mapping)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.topic = topic;
  s.mapping = std::move(mapping);
  s.node = RosNode::acquire();
  s.nh = std::make_unique<::ros::NodeHandle>();
  s.sub =
      s.nh->subscribe(topic, 16, &Impl::on_joy, impl_.get(), ::ros::TransportHints().tcpNoDelay());
}

RosJoyInput::~RosJoyInput() { impl_->sub.shutdown(); }

bool RosJoyInput::wait_for_publisher(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (impl_->sub.getNumPublishers() == 0) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

const InputSample& RosJoyInput::poll() {
  Impl& s = *impl_;
  const bool connected = s.sub.getNumPublishers() > 0;
  std::lock_guard lock(s.mutex);
  if (connected) {
    s.had_publisher = true;
  } else if (s.had_publisher) {
    s.fail(InputFault::kDeviceGone, "publisher disconnected");
  }
  if (s.fault != InputFault::kNone) {
    s.current = InputSample{};
    s.current.connected = false;
    return s.current;
  }
  const bool stale = s.mapping.timeout_s > 0.0 && s.messages > 0 &&
                     std::chrono::steady_clock::now() - s.newest_at >
                         std::chrono::duration<double>(s.mapping.timeout_s);
  if (stale) {
    // Neutral until a fresh message arrives: the stick may be still, or the publisher dead.
    ++s.stale_polls;
    s.current = InputSample{};
    s.presses = 0;
    return s.current;
  }
  s.current = s.newest;
  s.current.mode_presses = s.presses;
  s.presses = 0;
  s.current.connected = true;
  return s.current;
}

InputFault RosJoyInput::fault() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->fault;
}

std::string RosJoyInput::fault_message() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->fault_message;
}

std::uint64_t RosJoyInput::messages() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->messages;
}

}  // namespace telos::hardware::ros
