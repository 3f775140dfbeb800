#include "telos/models/operator/device_log.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include "telos/core/check.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {

constexpr std::string_view kHeader = "t_s,x,y,twist,mode_button,pressure";
constexpr std::array<std::string_view, 7> kColumns = {"t_s",         "x",        "y",   "twist",
                                                      "mode_button", "pressure", "goal"};
// Row times within this of a tick's time count as at that tick (docs/hardware.md).
constexpr double kTimeTolerance = 1e-9;

[[noreturn]] void fail(std::string_view source, int line, int column, const std::string& message) {
  throw InputError(InputLocation(std::string(source), line, column), message);
}

struct Cell {
  std::string_view text;
  int column = 1;  // 1-based
};

double parse_number(const Cell& cell, std::size_t index, std::string_view source, int line) {
  double value = 0.0;
  const char* first = cell.text.data();
  const char* last = first + cell.text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (cell.text.empty() || ec != std::errc() || end != last || !std::isfinite(value)) {
    fail(source, line, cell.column,
         std::string(kColumns[index]) + ": expected a finite number, got '" +
             std::string(cell.text) + "'");
  }
  return value;
}

double parse_unit(const Cell& cell, std::size_t index, std::string_view source, int line) {
  const double v = parse_number(cell, index, source, line);
  if (std::abs(v) > 1.0) {
    fail(source, line, cell.column,
         std::string(kColumns[index]) + ": expected a value in [-1, 1], got " + format_double(v));
  }
  return v;
}

// Splits `row` at commas into `cells`; returns how many there are (at most `cells.size()`,
// more is an error).
std::size_t split(std::string_view row, std::array<Cell, 7>& cells, std::size_t columns,
                  std::string_view source, int line) {
  std::size_t n = 0;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = row.find(',', begin);
    if (n == columns) {
      fail(source, line, static_cast<int>(begin) + 1,
           "expected " + std::to_string(columns) + " columns, got more");
    }
    const std::size_t len = comma == std::string_view::npos ? row.size() - begin : comma - begin;
    cells[n] = {row.substr(begin, len), static_cast<int>(begin) + 1};
    ++n;
    if (comma == std::string_view::npos) return n;
    begin = comma + 1;
  }
}

DeviceLogRow parse_row(std::string_view text, bool labelled, std::string_view source, int line) {
  const std::size_t columns = labelled ? 7 : 6;
  std::array<Cell, 7> cells{};
  const std::size_t n = split(text, cells, columns, source, line);
  if (n != columns) {
    fail(source, line, static_cast<int>(text.size()) + 1,
         "expected " + std::to_string(columns) + " columns, got " + std::to_string(n));
  }
  DeviceLogRow row;
  row.line = line;
  row.t_s = parse_number(cells[0], 0, source, line);
  for (std::size_t i = 0; i < 3; ++i)
    row.signal.axes[i] = parse_unit(cells[1 + i], 1 + i, source, line);
  if (cells[4].text != "0" && cells[4].text != "1") {
    fail(source, line, cells[4].column,
         "mode_button: expected 0 or 1, got '" + std::string(cells[4].text) + "'");
  }
  row.signal.button = cells[4].text == "1";
  row.signal.pressure = parse_unit(cells[5], 5, source, line);
  if (labelled) {
    if (cells[6].text.empty()) fail(source, line, cells[6].column, "goal: expected a goal name");
    row.goal = std::string(cells[6].text);
    row.goal_column = cells[6].column;
  }
  return row;
}

// The number of rows with t_s <= t (within the tolerance): the rows passed by time t.
std::size_t rows_passed(const std::vector<DeviceLogRow>& rows, double t) {
  std::size_t lo = 0;
  std::size_t hi = rows.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (rows[mid].t_s <= t + kTimeTolerance) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

}  // namespace

DeviceLogTick DeviceLog::at_tick(std::int64_t tick, double dt_s) const {
  TELOS_CHECK(dt_s > 0.0, "a device log replays at dt > 0");
  DeviceLogTick out;
  const double t = static_cast<double>(tick) * dt_s;
  if (rows.empty() || t > rows.back().t_s + dt_s + kTimeTolerance) {
    out.ended = true;
    return out;
  }
  const std::size_t now = tick < 0 ? 0 : rows_passed(rows, t);
  const std::size_t before =
      tick <= 0 ? 0 : rows_passed(rows, static_cast<double>(tick - 1) * dt_s);
  for (std::size_t i = before; i < now; ++i) {
    const bool held_before = i > 0 && rows[i - 1].signal.button;
    if (rows[i].signal.button && !held_before) ++out.presses;
  }
  if (now > 0) {
    out.row = now - 1;
    out.signal = rows[now - 1].signal;
  }
  return out;
}

DeviceLog read_device_log(std::istream& in, std::string_view source) {
  DeviceLog log;
  log.source = std::string(source);
  std::string text;
  if (!std::getline(in, text)) fail(source, 1, 1, "empty device log: expected a header");
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text == std::string(kHeader) + ",goal") {
    log.labelled = true;
  } else if (text != kHeader) {
    fail(source, 1, 1, "expected the header '" + std::string(kHeader) + "[,goal]'");
  }
  int line = 1;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    DeviceLogRow row = parse_row(text, log.labelled, source, line);
    if (row.t_s < 0.0 || (!log.rows.empty() && !(row.t_s > log.rows.back().t_s))) {
      fail(source, line, 1,
           "t_s: expected times increasing from 0, got " + format_double(row.t_s) +
               (log.rows.empty() ? "" : " after " + format_double(log.rows.back().t_s)));
    }
    log.rows.push_back(std::move(row));
  }
  if (log.rows.empty()) throw InputError(InputLocation(log.source), "the device log has no rows");
  return log;
}

DeviceLog read_device_log(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation(path.string()), "cannot open the device log");
  return read_device_log(in, path.string());
}

void write_device_log_header(std::ostream& out, bool labelled) {
  out << kHeader << (labelled ? ",goal\n" : "\n");
}

void write_device_log_row(std::ostream& out, double t_s, const DeviceSignal& signal,
                          std::string_view goal) {
  std::string row;
  append_double(row, t_s);
  for (const double a : signal.axes) {
    row += ',';
    append_double(row, a);
  }
  row += signal.button ? ",1," : ",0,";
  append_double(row, signal.pressure);
  if (!goal.empty()) {
    row += ',';
    row += goal;
  }
  row += '\n';
  out << row;
}

bool write_device_log_tick(std::ostream& out, double t_s, const DeviceSignal& signal,
                           bool previous_button, std::string_view goal) {
  TELOS_CHECK(signal.presses >= 0, "a tick's press count is >= 0");
  const bool rising = signal.button && !previous_button;
  const int presses = std::max(signal.presses, rising ? 1 : 0);
  // The buttons of the rows before the tick's own: a press (up, then down) for each press the
  // tick's own row does not make; its own row makes one when it is down after an up row.
  const int own = signal.button && presses > 0 ? 1 : 0;
  std::vector<bool> before;
  bool button = previous_button;
  for (int i = 0; i < presses - own; ++i) {
    if (button) before.push_back(false);
    before.push_back(true);
    button = true;
  }
  if (own == 1 && button) before.push_back(false);
  // Within half the replay's tolerance after t_s, so every row plays at this tick and not before.
  const double step =
      before.empty() ? 0.0 : 0.5 * kTimeTolerance / static_cast<double>(before.size());
  double t = t_s;
  DeviceSignal s = signal;
  for (const bool b : before) {
    s.button = b;
    write_device_log_row(out, t, s, goal);
    t = std::max(std::nextafter(t, std::numeric_limits<double>::infinity()), t + step);
  }
  write_device_log_row(out, t, signal, goal);
  return signal.button;
}

}  // namespace telos::models
