#include "telos/models/operator/log_operator.hpp"

#include <charconv>
#include <string>
#include <utility>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {

constexpr std::string_view kHeader = "tick,axis_x,axis_y,axis_twist,button,pressure";

[[noreturn]] void fail(std::string_view source, int line, int column, const std::string& message) {
  throw InputError(InputLocation(std::string(source), line, column), message);
}

double parse_double(std::string_view cell, std::string_view source, int line, int column) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    fail(source, line, column, "expected a number, got \"" + std::string(cell) + "\"");
  }
  return value;
}

long long parse_integer(std::string_view cell, std::string_view source, int line, int column) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size() || value < 0) {
    fail(source, line, column,
         "expected a non-negative integer, got \"" + std::string(cell) + "\"");
  }
  return value;
}

}  // namespace

DeviceLog read_device_log(std::istream& in, std::string_view source) {
  DeviceLog log;
  log.source = std::string(source);
  std::string text;
  int line = 1;
  if (!std::getline(in, text)) fail(source, 1, 1, "empty device log: expected a header");
  if (!text.empty() && text.back() == '\r') text.pop_back();
  bool with_goal = false;
  if (text == std::string(kHeader) + ",goal") {
    with_goal = true;
  } else if (text != kHeader) {
    fail(source, 1, 1, "expected the header \"" + std::string(kHeader) + "[,goal]\"");
  }
  const std::size_t columns = with_goal ? 7 : 6;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    std::array<std::string_view, 7> cells{};
    std::array<int, 7> starts{};
    std::size_t n = 0;
    std::size_t begin = 0;
    const std::string_view row(text);
    for (;;) {
      const std::size_t comma = row.find(',', begin);
      if (n == columns) fail(source, line, static_cast<int>(begin) + 1, "too many columns");
      cells[n] = row.substr(begin, comma == std::string_view::npos ? comma : comma - begin);
      starts[n] = static_cast<int>(begin) + 1;
      ++n;
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    if (n != columns) {
      fail(source, line, static_cast<int>(row.size()) + 1,
           "expected " + std::to_string(columns) + " columns, got " + std::to_string(n));
    }
    const long long tick = parse_integer(cells[0], source, line, starts[0]);
    if (tick != static_cast<long long>(log.rows.size())) {
      fail(source, line, starts[0],
           "expected tick " + std::to_string(log.rows.size()) + ", got " + std::to_string(tick));
    }
    DeviceSignal s;
    for (std::size_t i = 0; i < 3; ++i) {
      s.axes[i] = parse_double(cells[1 + i], source, line, starts[1 + i]);
    }
    const long long button = parse_integer(cells[4], source, line, starts[4]);
    if (button > 1) fail(source, line, starts[4], "button: expected 0 or 1");
    s.button = button == 1;
    s.pressure = parse_double(cells[5], source, line, starts[5]);
    log.rows.push_back(s);
    if (with_goal) {
      log.goals.push_back(
          static_cast<std::size_t>(parse_integer(cells[6], source, line, starts[6])));
    }
  }
  return log;
}

LogOperator::LogOperator(DeviceLog log) : log_(std::move(log)) {
  if (!log_.goals.empty() && log_.goals.size() != log_.rows.size()) {
    throw InputError(InputLocation(log_.source),
                     "device log: expected one goal label per row or none");
  }
}

OperatorState LogOperator::initial_state(RandomStream& /*rng*/) const { return {}; }

OperatorOutput LogOperator::step(const OperatorInput& input, const ControlInterface& /*interface*/,
                                 const InterfaceState& /*display*/,
                                 const ReferenceProvider& /*references*/, OperatorState* state,
                                 RandomStream& /*rng*/) const {
  TELOS_CHECK(state != nullptr, "LogOperator::step needs a state");
  TELOS_CHECK(input.tick == state->last_tick + 1, "operator steps must come once per tick");
  state->last_tick = input.tick;
  OperatorOutput out;
  const auto row = static_cast<std::size_t>(input.tick);
  if (input.tick < 0 || row >= log_.rows.size()) {
    out.status = OperatorStatus::kLogEnded;
    return out;
  }
  out.signal = log_.rows[row];
  if (!log_.goals.empty()) out.intended_goal = log_.goals[row];
  return out;
}

}  // namespace telos::models
