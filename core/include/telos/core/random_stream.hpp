#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace telos {

/// SplitMix64's finaliser: a bijective 64-bit mix, used to derive seeds.
[[nodiscard]] std::uint64_t mix64(std::uint64_t x);
/// FNV-1a 64-bit hash of a name (stable across platforms and runs).
[[nodiscard]] std::uint64_t hash_name(std::string_view name);

/// One component's private random stream: xoshiro256** seeded through SplitMix64.
/// Streams are derived, never global: `derive(root_seed, name, trial)` gives the same stream for
/// the same triple on every platform. Distributions are telos's own, on the raw 64-bit output, so
/// a seed gives the same numbers whatever the standard library.
class RandomStream {
 public:
  /// A stream seeded directly from `seed`.
  explicit RandomStream(std::uint64_t seed = 0);
  /// The stream of component `name` in trial `trial_index` of a run seeded with `root_seed`.
  [[nodiscard]] static RandomStream derive(std::uint64_t root_seed, std::string_view name,
                                           std::uint64_t trial_index);
  /// A child stream named `name`, independent of this one and of other names; this is unchanged.
  [[nodiscard]] RandomStream split(std::string_view name) const;

  /// The next raw 64 bits.
  std::uint64_t next_u64();
  /// Uniform on [0, 1) with 53 random bits.
  double uniform();
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi);
  /// An integer uniform on [0, n), without modulo bias. @pre n >= 1.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal (Box–Muller on two uniforms; the second value is discarded so that the
  /// stream's state is only the engine's).
  double normal();
  /// Advances the stream exactly as `normal()` does, without computing the value: for a draw
  /// whose value nobody reads, so that the draws after it stay the same.
  void skip_normal();
  /// Normal with mean `mean` and standard deviation `sd` (sd >= 0).
  double normal(double mean, double sd);
  /// Exponential with rate `lambda` > 0.
  double exponential(double lambda);
  /// True with probability p.
  bool bernoulli(double p);

  friend bool operator==(const RandomStream&, const RandomStream&) = default;

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace telos
