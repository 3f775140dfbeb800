#pragma once
/// @file ROS 1 message types usable from C++20. Generated ROS 1 messages (and roscpp's
/// serializers) name their containers' allocators `Allocator::rebind<T>::other`, with
/// `std::allocator<void>` by default; C++20 removed `std::allocator<T>::rebind`, so the default
/// typedefs (`sensor_msgs::JointState`, …) do not compile. The same templates over
/// `MessageAllocator<void>` are the same messages on the wire (md5, datatype and serializers are
/// defined for any allocator); their strings and vectors use `MessageAllocator<T>`, which is
/// `std::allocator<T>` with `rebind` put back. Include only from files that build against roscpp
/// (hardware/ros/src, the ROS test nodes).

#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Joy.h>

#include <memory>
#include <string>
#include <string_view>

namespace telos::hardware::ros {

/// `std::allocator<T>` with the `rebind` member that ROS 1's generated code needs.
template <class T>
struct MessageAllocator : std::allocator<T> {
  MessageAllocator() noexcept = default;
  template <class U>
  MessageAllocator(const MessageAllocator<U>& /*other*/) noexcept {}  // NOLINT: rebinding
  template <class U>
  struct rebind {
    using other = MessageAllocator<U>;
  };
};

using JointStateMessage = sensor_msgs::JointState_<MessageAllocator<void>>;
using JoyMessage = sensor_msgs::Joy_<MessageAllocator<void>>;
/// The string type of message fields.
using MessageString = std::basic_string<char, std::char_traits<char>, MessageAllocator<char>>;

}  // namespace telos::hardware::ros
