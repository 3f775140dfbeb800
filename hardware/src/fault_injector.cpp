#include "telos/hardware/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

void check_probability(double p, const char* name) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw InputError(
        InputLocation("fault options"),
        std::string(name) + " must be a probability in [0, 1], got " + std::to_string(p));
  }
}

}  // namespace

FaultInjector::FaultInjector(FaultOptions options, RandomStream rng)
    : options_(options), rng_(rng) {
  check_probability(options_.loss, "loss");
  check_probability(options_.duplicate, "duplicate");
  check_probability(options_.reorder, "reorder");
  check_probability(options_.corrupt, "corrupt");
  if (options_.duplicate + options_.reorder + options_.corrupt > 1.0 + 1e-12) {
    throw InputError(InputLocation("fault options"),
                     "duplicate + reorder + corrupt must not exceed 1");
  }
  if (!(std::isfinite(options_.latency_s) && options_.latency_s >= 0.0 &&
        std::isfinite(options_.jitter_s) && options_.jitter_s >= 0.0)) {
    throw InputError(InputLocation("fault options"), "latency and jitter must be finite, >= 0");
  }
  if (!(std::isfinite(options_.spike_period_s) && options_.spike_period_s >= 0.0 &&
        std::isfinite(options_.spike_length_s) && options_.spike_length_s >= 0.0)) {
    throw InputError(InputLocation("fault options"),
                     "spike period and length must be finite, >= 0");
  }
}

bool FaultInjector::active() const {
  return options_.loss > 0 || options_.duplicate > 0 || options_.reorder > 0 ||
         options_.corrupt > 0 || options_.latency_s > 0 || options_.jitter_s > 0;
}

void FaultInjector::enqueue(const Item& item) { queue_.push_back(item); }

void FaultInjector::push(std::span<const std::uint8_t> datagram, std::int64_t now_ns) {
  ++counters_.offered;
  // Fixed draws per packet: the fate of packet i depends on the seed and i only.
  const double u_loss = rng_.uniform();
  const double u_fault = rng_.uniform();
  const double u_jitter = rng_.uniform();
  const std::uint64_t corrupt_at = rng_.next_u64();
  const auto corrupt_xor = static_cast<std::uint8_t>(1 + rng_.below(255));

  if (u_loss < options_.loss) {
    ++counters_.lost;
    return;
  }
  Item item;
  item.size = std::min(datagram.size(), item.bytes.size());
  std::copy_n(datagram.begin(), item.size, item.bytes.begin());
  if (!origin_ns_) origin_ns_ = now_ns;
  bool in_spike = true;
  if (options_.spike_period_s > 0.0) {
    const double t = static_cast<double>(now_ns - *origin_ns_) * 1e-9;
    in_spike = std::fmod(t, options_.spike_period_s) < options_.spike_length_s;
  }
  const double delay_s =
      in_spike ? std::max(0.0, options_.latency_s + options_.jitter_s * (2.0 * u_jitter - 1.0))
               : 0.0;
  if (delay_s > 0.0) ++counters_.delayed;
  item.due_ns = std::max<std::int64_t>(now_ns + std::llround(delay_s * 1e9), last_due_ns_);
  last_due_ns_ = item.due_ns;

  if (held_) {
    // This packet releases the held one and goes out intact, so that the held one is seen late.
    enqueue(item);
    held_->due_ns = item.due_ns;
    enqueue(*held_);
    held_.reset();
    ++counters_.reordered;
    return;
  }
  const double d = options_.duplicate;
  const double r = d + options_.reorder;
  const double c = r + options_.corrupt;
  if (u_fault < d) {
    enqueue(item);
    enqueue(item);
    ++counters_.duplicated;
  } else if (u_fault < r) {
    held_ = item;
  } else if (u_fault < c && item.size > 0) {
    item.bytes[corrupt_at % item.size] ^= corrupt_xor;
    enqueue(item);
    ++counters_.corrupted;
  } else {
    enqueue(item);
  }
}

void FaultInjector::deliver_due(std::int64_t now_ns,
                                const std::function<void(std::span<const std::uint8_t>)>& deliver) {
  while (!queue_.empty() && queue_.front().due_ns <= now_ns) {
    const Item item = queue_.front();
    queue_.pop_front();
    ++counters_.delivered;
    deliver(std::span<const std::uint8_t>(item.bytes.data(), item.size));
  }
}

}  // namespace telos::hardware
