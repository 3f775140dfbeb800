#include "telos/scenarios/replay_trace.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

[[noreturn]] void fail(std::string_view source, int line, int column, const std::string& what) {
  throw InputError(InputLocation(std::string(source), line, column), what);
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_number(const std::string& text, double* value) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, *value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(*value);
}

// The columns that must hold numbers in every row.
std::vector<std::string> numeric_columns(const ReplayTrace& t) {
  std::vector<std::string> out = {"t", "gripper", "ee_x", "ee_y", "ee_z", "alpha"};
  for (int i = 1; i <= 6; ++i) out.push_back("q" + std::to_string(i));
  for (const char* prefix : {"uh_", "ub_"}) {
    for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"}) {
      out.push_back(std::string(prefix) + axis);
    }
  }
  for (const auto& e : t.estimators) {
    out.push_back(e + ".confidence");
    for (const auto& g : t.goals) out.push_back(e + ".p." + g);
  }
  return out;
}

void find_estimators_and_goals(ReplayTrace* t) {
  constexpr std::string_view kMap = ".map";
  for (const auto& c : t->columns) {
    if (c.size() > kMap.size() && c.ends_with(kMap)) {
      t->estimators.push_back(c.substr(0, c.size() - kMap.size()));
    }
  }
  if (t->estimators.empty()) {
    fail(t->source, 1, 1, "no estimator columns: expected at least one '<estimator>.map' column");
  }
  const std::string prefix = t->estimators.front() + ".p.";
  for (const auto& c : t->columns) {
    if (c.starts_with(prefix)) t->goals.push_back(c.substr(prefix.size()));
  }
  if (t->goals.empty()) fail(t->source, 1, 1, "no '" + prefix + "<goal>' belief columns");
}

}  // namespace

std::optional<std::size_t> ReplayTrace::find(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

std::size_t ReplayTrace::at(std::string_view name) const {
  const auto c = find(name);
  TELOS_CHECK(c.has_value(), "a replay trace column the reader did not check");
  return *c;
}

double ReplayTrace::number(std::size_t row, std::size_t column) const {
  double v = 0.0;
  const bool ok = parse_number(rows.at(row).at(column), &v);
  TELOS_CHECK(ok, "a replay trace number the reader did not check");
  return v;
}

ReplayTrace read_replay_trace(std::istream& in, std::string_view source) {
  ReplayTrace t;
  t.source = std::string(source);
  std::string line;
  if (!std::getline(in, line)) fail(source, 1, 1, "empty trace: expected a header");
  t.columns = split(line);
  find_estimators_and_goals(&t);
  std::vector<std::string> required = numeric_columns(t);
  for (const char* c : {"mode", "true_goal"}) required.emplace_back(c);
  for (const auto& e : t.estimators) required.push_back(e + ".map");
  for (const auto& c : required) {
    if (!t.find(c)) fail(source, 1, 1, "missing column '" + c + "'");
  }
  std::vector<std::size_t> numeric;
  for (const auto& c : numeric_columns(t)) numeric.push_back(*t.find(c));
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto cells = split(line);
    if (cells.size() != t.columns.size()) {
      fail(source, line_number, 1,
           "expected " + std::to_string(t.columns.size()) + " cells as in the header, got " +
               std::to_string(cells.size()));
    }
    for (const std::size_t c : numeric) {
      double v = 0.0;
      if (!parse_number(cells[c], &v)) {
        int column = 1;
        for (std::size_t i = 0; i < c; ++i) column += static_cast<int>(cells[i].size()) + 1;
        fail(source, line_number, column,
             "column '" + t.columns[c] + "': expected a finite number, got '" + cells[c] + "'");
      }
    }
    t.rows.push_back(std::move(cells));
  }
  if (t.rows.empty()) fail(source, 2, 1, "the trace has a header but no rows");
  return t;
}

}  // namespace telos::scenarios
