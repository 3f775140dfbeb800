#include "telos/hardware/hil_status_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::hardware {

StatusStyle automatic_status_style(std::FILE* stream) {
  return ::isatty(::fileno(stream)) == 1 ? StatusStyle::kLive : StatusStyle::kLines;
}

HilStatusLine::HilStatusLine(StatusStyle style, std::FILE* stream, double dt_s)
    : style_(style), stream_(stream) {
  TELOS_CHECK(dt_s > 0.0 && std::isfinite(dt_s), "HilStatusLine: dt must be positive");
  const double period_s = style == StatusStyle::kLive ? 0.1 : 1.0;
  every_ticks_ = std::max<std::int64_t>(1, std::llround(period_s / dt_s));
}

std::size_t HilStatusLine::format(const HilStatus& s, std::span<char> out) {
  if (out.empty()) return 0;
  const int n = std::snprintf(
      out.data(), out.size(),
      "t %.2f s  mode %.*s  %.*s %.*s C %.2f  alpha %.2f  link %s (lost %llu, %lld ticks without "
      "state)",
      s.t_s, static_cast<int>(s.mode.size()), s.mode.data(), static_cast<int>(s.estimator.size()),
      s.estimator.data(), static_cast<int>(s.map_goal.size()), s.map_goal.data(), s.confidence,
      s.alpha, s.fresh ? "ok" : "waiting", static_cast<unsigned long long>(s.states_lost),
      static_cast<long long>(s.ticks_without_state));
  if (n < 0) return 0;
  return std::min(static_cast<std::size_t>(n), out.size() - 1);
}

void HilStatusLine::update(std::int64_t tick, const HilStatus& status) {
  if (style_ == StatusStyle::kNone || tick % every_ticks_ != 0) return;
  const std::size_t n = format(status, buffer_);
  if (style_ == StatusStyle::kLive) {
    // Carriage return, the line, then clear what a longer previous line left behind.
    std::fprintf(stream_, "\r%.*s\033[K", static_cast<int>(n), buffer_.data());
    open_line_ = true;
  } else {
    std::fprintf(stream_, "%.*s\n", static_cast<int>(n), buffer_.data());
  }
  std::fflush(stream_);
}

void HilStatusLine::finish() {
  if (open_line_) std::fputc('\n', stream_);
  open_line_ = false;
  std::fflush(stream_);
}

}  // namespace telos::hardware
