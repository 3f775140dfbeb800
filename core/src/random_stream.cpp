#include "telos/core/random_stream.hpp"

#include <cmath>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

RandomStream::RandomStream(std::uint64_t seed) {
  // SplitMix64 expands the seed into the four words of xoshiro's state (never all zero).
  std::uint64_t x = seed;
  for (auto& word : s_) {
    x += 0x9e3779b97f4a7c15ULL;
    word = mix64(x - 0x9e3779b97f4a7c15ULL);
  }
}

RandomStream RandomStream::derive(std::uint64_t root_seed, std::string_view name,
                                  std::uint64_t trial_index) {
  const std::uint64_t key =
      mix64(mix64(root_seed) ^ mix64(hash_name(name) + 0x632be59bd9b4e019ULL) ^
            mix64(trial_index ^ 0xd1b54a32d192ed03ULL));
  return RandomStream(key);
}

RandomStream RandomStream::split(std::string_view name) const {
  return RandomStream(mix64(s_[0] ^ mix64(s_[1] + hash_name(name)) ^ rotl(s_[2], 17) ^ s_[3]));
}

std::uint64_t RandomStream::next_u64() {
  // xoshiro256** 1.0 (Blackman and Vigna).
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double RandomStream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::uint64_t RandomStream::below(std::uint64_t n) {
  TELOS_CHECK(n >= 1, "below(n) needs n >= 1");
  // Rejection on the top of the range removes modulo bias.
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % n);
  std::uint64_t x = next_u64();
  while (x >= limit) x = next_u64();
  return x % n;
}

double RandomStream::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void RandomStream::skip_normal() {
  (void)next_u64();  // the two uniforms `normal` draws
  (void)next_u64();
}

double RandomStream::normal(double mean, double sd) { return mean + sd * normal(); }

double RandomStream::exponential(double lambda) {
  TELOS_CHECK(lambda > 0.0, "exponential rate must be positive");
  return -std::log(1.0 - uniform()) / lambda;
}

bool RandomStream::bernoulli(double p) { return uniform() < p; }

}  // namespace telos
