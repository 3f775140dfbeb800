#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <span>

#include "telos/core/random_stream.hpp"
#include "telos/hardware/protocol.hpp"

namespace telos::hardware {

/// Impairments of one direction of a packet stream (probabilities per packet).
struct FaultOptions {
  double loss = 0.0;       ///< dropped
  double duplicate = 0.0;  ///< delivered twice
  double reorder = 0.0;    ///< held back and delivered right after the next packet
  double corrupt = 0.0;    ///< one byte changed
  double latency_s = 0.0;  ///< added delay, s
  double jitter_s = 0.0;   ///< delay varies uniformly in ±jitter (never below 0), s
  /// Latency spikes: when > 0, the latency and jitter apply only during the first
  /// `spike_length_s` of every `spike_period_s`, counted from the first packet, s.
  double spike_period_s = 0.0;
  double spike_length_s = 0.0;
};

/// What an injector did; with `FaultOptions` exclusive faults a receiver's counters match these:
/// duplicates == duplicated, out-of-order == reordered, malformed == corrupted, lost == lost.
struct FaultCounters {
  std::uint64_t offered = 0;
  std::uint64_t lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t delayed = 0;    ///< packets given a delay > 0
  std::uint64_t delivered = 0;  ///< datagrams handed on (duplicates count twice)
};

/// A seeded packet-stream impairment for the fake driver and tests. Each packet independently
/// may be lost; a packet that survives gets at most one of duplicate / reorder / corrupt (drawn
/// from one uniform, so their probabilities must sum to <= 1), so every injected fault shows up
/// as exactly one receiver-side count. Delay keeps order (a FIFO line) unless a reorder is drawn.
/// Every packet draws the same number of random values, so the same seed gives the same fates.
class FaultInjector {
 public:
  /// @pre probabilities in [0, 1] with duplicate + reorder + corrupt <= 1, latency and jitter
  /// >= 0; throws `telos::InputError` otherwise.
  FaultInjector(FaultOptions options, RandomStream rng);

  /// Offers one datagram at time `now_ns` (of at most `kMaxPacketSize` bytes; longer ones are cut).
  void push(std::span<const std::uint8_t> datagram, std::int64_t now_ns);
  /// Hands every datagram due by `now_ns` to `deliver`, in delivery order.
  void deliver_due(std::int64_t now_ns,
                   const std::function<void(std::span<const std::uint8_t>)>& deliver);
  /// Datagrams waiting (delayed or held back).
  [[nodiscard]] std::size_t pending() const { return queue_.size() + (held_ ? 1 : 0); }
  [[nodiscard]] const FaultCounters& counters() const { return counters_; }
  [[nodiscard]] bool active() const;

 private:
  struct Item {
    std::int64_t due_ns = 0;
    std::array<std::uint8_t, kMaxPacketSize> bytes{};
    std::size_t size = 0;
  };
  void enqueue(const Item& item);

  FaultOptions options_;
  RandomStream rng_;
  std::deque<Item> queue_;  // in delivery order; due times never decrease
  std::optional<Item> held_;
  std::int64_t last_due_ns_ = 0;
  std::optional<std::int64_t> origin_ns_;
  FaultCounters counters_;
};

}  // namespace telos::hardware
