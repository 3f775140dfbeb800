#include "telos/scenarios/realism_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace telos::scenarios {

namespace {

constexpr std::array<std::string_view, kRealismStatisticCount> kNames = {
    "speed",      "goal_angle",        "idle_fraction", "idle_bout", "error_correlation_time",
    "path_ratio", "time_per_distance", "velocity_peaks"};

void add(RealismSamples* s, RealismStatistic which, double value) {
  s->values[static_cast<std::size_t>(which)].push_back(value);
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The first lag (in rows) where the autocorrelation of `x` falls below 1/e, or 0 when it does
// not within half the series.
std::size_t decorrelation_lag(const std::vector<double>& x) {
  const auto n = x.size();
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(n);
  double var = 0.0;
  for (const double v : x) var += (v - mean) * (v - mean);
  if (var <= 0.0) return 0;
  for (std::size_t lag = 1; lag <= n / 2; ++lag) {
    double c = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) c += (x[i] - mean) * (x[i + lag] - mean);
    if (c / var < std::exp(-1.0)) return lag;
  }
  return 0;
}

// Peaks of the speed profile: a local maximum above 20 % of the reach's top speed counts once
// the speed has fallen below half of the previous counted peak.
int velocity_peaks(const std::vector<double>& speed) {
  const double top = *std::max_element(speed.begin(), speed.end());
  int peaks = 0;
  bool armed = true;
  double last = 0.0;
  for (std::size_t i = 0; i < speed.size(); ++i) {
    const double before = i == 0 ? 0.0 : speed[i - 1];
    const double after = i + 1 < speed.size() ? speed[i + 1] : 0.0;
    if (!armed && speed[i] < 0.5 * last) armed = true;
    if (armed && speed[i] > 0.2 * top && speed[i] >= before && speed[i] >= after &&
        (speed[i] > before || speed[i] > after)) {
      ++peaks;
      armed = false;
      last = speed[i];
    }
  }
  return peaks;
}

// The cumulative distributions of sorted `a` and `b` compared at every sample point.
template <typename F>
void walk_cdfs(const std::vector<double>& a, const std::vector<double>& b, F&& f) {
  std::size_t i = 0;
  std::size_t j = 0;
  const auto na = static_cast<double>(a.size());
  const auto nb = static_cast<double>(b.size());
  double x = std::min(a.front(), b.front());
  while (i < a.size() || j < b.size()) {
    const double next = j >= b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
    f(x, next, static_cast<double>(i) / na, static_cast<double>(j) / nb);
    while (i < a.size() && a[i] == next) ++i;
    while (j < b.size() && b[j] == next) ++j;
    x = next;
  }
}

}  // namespace

std::string_view realism_statistic_name(RealismStatistic statistic) {
  return kNames[static_cast<std::size_t>(statistic)];
}

void add_realism_samples(const RealismTrajectory& r, RealismSamples* s) {
  using S = RealismStatistic;
  if (r.position.size() != r.t.size() || r.command.size() != r.t.size()) return;
  // A reach ends at its first row within kReachEndRadius of the goal, as the recordings do.
  ++s->reaches;
  std::size_t n = r.t.size();
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if ((r.goal - r.position[i]).norm() <= kReachEndRadius) {
      n = i + 1;
      break;
    }
  }
  if (std::any_of(r.position.begin(), r.position.end(),
                  [&](const Vec3& p) { return (r.goal - p).norm() <= kArrivalRadius; })) {
    ++s->arrived;
  }
  if (n < 3) return;
  std::vector<double> speed(n);
  std::size_t last_moving = n;
  for (std::size_t i = 0; i < n; ++i) {
    speed[i] = r.command[i].norm();
    if (speed[i] >= kIdleSpeed) last_moving = i;
  }
  if (last_moving == n) return;
  const double start_distance = (r.goal - r.position.front()).norm();
  std::vector<double> angles;
  std::size_t idle = 0;
  double bout_start = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (speed[i] < kIdleSpeed) {
      ++idle;
      if (bout_start < 0.0) bout_start = r.t[i];
      continue;
    }
    if (bout_start >= 0.0) add(s, S::kIdleBout, r.t[i] - bout_start);
    bout_start = -1.0;
    add(s, S::kSpeed, speed[i]);
    const Vec3 to_goal = r.goal - r.position[i];
    const double angle = angle_between(r.command[i], to_goal);
    angles.push_back(angle);
    add(s, S::kGoalAngle, angle);
    const double progress = start_distance > 0.0 ? 1.0 - to_goal.norm() / start_distance : 1.0;
    const auto bin = static_cast<std::size_t>(std::clamp(progress, 0.0, 0.999) * kProgressBins);
    s->angle_sum[bin] += angle;
    ++s->angle_count[bin];
  }
  add(s, S::kIdleFraction, static_cast<double>(idle) / static_cast<double>(n));
  const double mean_dt = (r.t[n - 1] - r.t.front()) / static_cast<double>(n - 1);
  if (const std::size_t lag = decorrelation_lag(angles); lag > 0)
    add(s, S::kErrorCorrelationTime, static_cast<double>(lag) * mean_dt);
  double path = 0.0;
  for (std::size_t i = 1; i < n; ++i) path += (r.position[i] - r.position[i - 1]).norm();
  if (start_distance > 0.0) {
    add(s, S::kPathRatio, path / start_distance);
    add(s, S::kTimePerDistance, (r.t[n - 1] - r.t.front()) / start_distance);
  }
  add(s, S::kVelocityPeaks, velocity_peaks(speed));
}

double wasserstein1(std::vector<double> a, std::vector<double> b) {
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return INFINITY;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  double w = 0.0;
  walk_cdfs(a, b, [&](double x0, double x1, double fa, double fb) {
    w += std::abs(fa - fb) * (x1 - x0);
  });
  return w;
}

double ks_distance(std::vector<double> a, std::vector<double> b) {
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return 1.0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  // The sup of |F_a − F_b| is reached just after a sample point.
  double d = 0.0;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() || j < b.size()) {
    const double next = j >= b.size() || (i < a.size() && a[i] <= b[j]) ? a[i] : b[j];
    while (i < a.size() && a[i] == next) ++i;
    while (j < b.size() && b[j] == next) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / static_cast<double>(a.size()) -
                             static_cast<double>(j) / static_cast<double>(b.size())));
  }
  return d;
}

}  // namespace telos::scenarios
