#include "telos/hardware/recorded_input.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

constexpr std::array<const char*, 6> kColumns = {"t_s",   "x",           "y",
                                                 "twist", "mode_button", "pressure"};

double parse_cell(const std::string& cell, const std::string& file, int line, int column) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(InputLocation(file, line),
                     std::string(kColumns[static_cast<std::size_t>(column)]) +
                         ": expected a finite number, got '" + cell + "'");
  }
  return v;
}

RecordedSample parse_row(const std::string& text, const std::string& file, int line) {
  std::array<double, 6> v{};
  std::stringstream row(text);
  std::string cell;
  int column = 0;
  while (std::getline(row, cell, ',')) {
    if (column >= 6) throw InputError(InputLocation(file, line), "expected 6 columns, got more");
    v[static_cast<std::size_t>(column)] = parse_cell(cell, file, line, column);
    ++column;
  }
  if (column != 6) {
    throw InputError(InputLocation(file, line),
                     "expected 6 columns, got " + std::to_string(column));
  }
  for (const int c : {1, 2, 3, 5}) {
    if (std::abs(v[static_cast<std::size_t>(c)]) > 1.0) {
      throw InputError(
          InputLocation(file, line),
          std::string(kColumns[static_cast<std::size_t>(c)]) + ": expected a value in [-1, 1]");
    }
  }
  if (v[4] != 0.0 && v[4] != 1.0) {
    throw InputError(InputLocation(file, line), "mode_button: expected 0 or 1");
  }
  RecordedSample r;
  r.t_s = v[0];
  r.sample.x = v[1];
  r.sample.y = v[2];
  r.sample.twist = v[3];
  r.sample.mode_button = v[4] == 1.0;
  r.sample.pressure = v[5];
  return r;
}

}  // namespace

RecordedInput::RecordedInput(std::vector<RecordedSample> rows, double dt_s, std::string name)
    : rows_(std::move(rows)), dt_s_(dt_s), name_(std::move(name)) {
  TELOS_CHECK(dt_s_ > 0.0 && std::isfinite(dt_s_), "RecordedInput needs dt > 0");
}

RecordedInput RecordedInput::load(const std::filesystem::path& path, double dt_s) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation(file), "cannot open the device log");
  std::string text;
  if (!std::getline(in, text) || text != "t_s,x,y,twist,mode_button,pressure") {
    throw InputError(InputLocation(file, 1),
                     "expected the header 't_s,x,y,twist,mode_button,pressure'");
  }
  std::vector<RecordedSample> rows;
  int line = 1;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty()) continue;
    RecordedSample r = parse_row(text, file, line);
    if (r.t_s < 0.0 || (!rows.empty() && r.t_s <= rows.back().t_s)) {
      throw InputError(InputLocation(file, line),
                       "t_s: expected times increasing from 0, got " + std::to_string(r.t_s));
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(InputLocation(file), "the device log has no rows");
  return RecordedInput(std::move(rows), dt_s, file);
}

const InputSample& RecordedInput::poll() {
  if (fault_ != InputFault::kNone) return current_;
  const double t = static_cast<double>(tick_) * dt_s_;
  ++tick_;
  if (!rows_.empty() && t > rows_.back().t_s + dt_s_ + 1e-9) {
    fault_ = InputFault::kEndOfFile;
    fault_message_ = name_ + ": " + std::string(input_fault_name(fault_)) + " (played out)";
    current_ = InputSample{};
    current_.connected = false;
    return current_;
  }
  int presses = 0;
  while (next_ < rows_.size() && rows_[next_].t_s <= t + 1e-9) {
    const bool pressed = rows_[next_].sample.mode_button;
    if (pressed && !held_) ++presses;
    held_ = pressed;
    current_ = rows_[next_].sample;
    ++next_;
  }
  current_.mode_presses = presses;
  current_.connected = true;
  return current_;
}

}  // namespace telos::hardware
