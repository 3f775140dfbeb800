#include "telos/scenarios/sweep_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {

ProgressStyle parse_progress_style(const std::string& name) {
  if (name == "auto") return ProgressStyle::kAutomatic;
  if (name == "bar") return ProgressStyle::kBar;
  if (name == "lines") return ProgressStyle::kLines;
  if (name == "none") return ProgressStyle::kNone;
  throw InputError({"--progress"}, "expected auto, bar, lines or none, got '" + name + "'");
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--";
  const auto s = static_cast<long long>(std::ceil(seconds));
  char buf[48];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%llds", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  }
  return buf;
}

std::string format_progress_bar(std::size_t done, std::size_t total, double rate,
                                std::size_t width) {
  const double fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const auto filled =
      std::min(width, static_cast<std::size_t>(fraction * static_cast<double>(width)));
  // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict) on "[" + std::string(...).
  std::string line = "[";
  line.append(filled, '#');
  line.append(width - filled, '.');
  line += ']';
  char buf[160];
  const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : -1.0;
  std::snprintf(buf, sizeof buf, "  %zu/%zu trials (%.1f%%)  %.1f trials/s  ETA %s", done, total,
                100.0 * fraction, rate, format_duration(eta).c_str());
  return line + buf;
}

SweepProgress::SweepProgress(std::FILE* out, ProgressStyle style, std::size_t total,
                             std::size_t already_done)
    : out_(out),
      style_(style),
      total_(total),
      already_done_(already_done),
      done_(already_done),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  if (out_ == nullptr) style_ = ProgressStyle::kNone;
  if (style_ == ProgressStyle::kAutomatic) {
    style_ = isatty(fileno(out_)) ? ProgressStyle::kBar : ProgressStyle::kLines;
  }
  if (style_ == ProgressStyle::kBar) draw();
}

double SweepProgress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SweepProgress::draw() {
  const double elapsed = elapsed_s();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_ - already_done_) / elapsed : 0.0;
  std::fprintf(out_, "\r%s\x1b[K", format_progress_bar(done_, total_, rate).c_str());
  std::fflush(out_);
  last_draw_ = std::chrono::steady_clock::now();
  drawn_ = true;
}

void SweepProgress::trials_stored(std::size_t count) {
  done_ += count;
  if (style_ != ProgressStyle::kBar) return;
  if (std::chrono::steady_clock::now() - last_draw_ >= std::chrono::milliseconds(100) ||
      done_ == total_) {
    draw();
  }
}

void SweepProgress::cell_finished(std::size_t cell, std::size_t cell_count,
                                  const std::vector<Override>& values) {
  if (style_ != ProgressStyle::kLines) return;
  std::string what;
  for (const auto& v : values) what += (what.empty() ? "" : " ") + v.path + "=" + v.value;
  const double elapsed = elapsed_s();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_ - already_done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : -1.0;
  std::fprintf(out_, "cell %zu/%zu done%s%s%s: %zu/%zu trials, %.1f trials/s, ETA %s\n", cell + 1,
               cell_count, what.empty() ? "" : " (", what.c_str(), what.empty() ? "" : ")", done_,
               total_, rate, format_duration(eta).c_str());
  std::fflush(out_);
}

void SweepProgress::finish() {
  if (style_ != ProgressStyle::kBar) return;
  draw();
  std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace telos::scenarios
