#pragma once

#include <algorithm>
#include <deque>
#include <span>
#include <vector>

#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/robot_link.hpp"

namespace telos::hardware::testing {

/// A RobotLink wired straight to an ArmDriver in the same process, through the real wire format.
/// The test decides when the driver ticks (`driver_tick`), and can silence or delay its answers.
class InProcessLink final : public RobotLink {
 public:
  explicit InProcessLink(ArmDriver& driver) : driver_(&driver) {}

  bool send(const CommandPacket& command) override {
    sent.push_back(command);
    ++counters_.commands_sent;
    if (dead) {
      ++counters_.refused;
      return false;
    }
    driver_->receive(encode_command(command));
    return true;
  }
  std::optional<StatePacket> poll() override {
    std::optional<StatePacket> fresh;
    while (!inbox_.empty() && inbox_.front().first <= ticks_) {
      if (receiver_.offer(inbox_.front().second) == Receipt::kAccepted) fresh = receiver_.newest();
      inbox_.pop_front();
    }
    counters_.states = receiver_.counters();
    return fresh;
  }
  [[nodiscard]] const LinkCounters& counters() const override { return counters_; }
  [[nodiscard]] bool peer_unreachable() const override { return dead; }
  [[nodiscard]] std::string describe() const override { return "in-process"; }

  /// One driver tick; its state reaches `poll` after `delay_ticks` more driver ticks.
  void driver_tick() {
    ++ticks_;
    if (dead) return;
    driver_->step();
    if (mute) return;
    const StateBytes b = encode_state(driver_->make_state());
    inbox_.emplace_back(ticks_ + delay_ticks, std::vector<std::uint8_t>(b.begin(), b.end()));
  }

  /// Queues a raw datagram as if the driver had sent it now.
  void inject(std::span<const std::uint8_t> datagram) {
    inbox_.emplace_back(ticks_, std::vector<std::uint8_t>(datagram.begin(), datagram.end()));
  }

  bool mute = false;  ///< the driver runs but says nothing
  bool dead = false;  ///< the driver is gone: sends are refused
  int delay_ticks = 0;
  std::vector<CommandPacket> sent;

 private:
  ArmDriver* driver_;
  std::int64_t ticks_ = 0;
  std::deque<std::pair<std::int64_t, std::vector<std::uint8_t>>> inbox_;
  PacketReceiver<StatePacket> receiver_{&parse_state};
  LinkCounters counters_;
};

}  // namespace telos::hardware::testing
