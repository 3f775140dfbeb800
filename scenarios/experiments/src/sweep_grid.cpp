#include "telos/scenarios/sweep_grid.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "telos/core/check.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/input_bounds.hpp"

namespace telos::scenarios {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(std::string_view source, std::string_view key, const std::string& what) {
  throw InputError({std::string(source)}, std::string(key) + ": " + what);
}

// The whole of `text` as a finite number, or nothing.
std::optional<double> parse_number(std::string_view text) {
  const std::string s(trim(text));
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::size_t> parse_count(std::string_view text) {
  const std::string_view s = trim(text);
  std::size_t n = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return n;
}

}  // namespace

std::string describe_cell(std::size_t cell, const std::vector<Override>& values) {
  std::string out = "sweep cell " + std::to_string(cell);
  for (std::size_t k = 0; k < values.size(); ++k) {
    out += (k == 0 ? ": " : ", ") + values[k].path + "=" + values[k].value;
  }
  return out;
}

void SweepGrid::add_axis(GridAxis axis, std::string_view source) {
  if (axis.key.empty()) fail(source, "", "expected a key path before '='");
  if (axis.values.empty()) fail(source, axis.key, "expected at least one value");
  for (const auto& existing : axes_) {
    if (existing.key == axis.key) fail(source, axis.key, "this key is already swept");
  }
  axes_.push_back(std::move(axis));
}

void check_sweep_size(const SweepGrid& grid, std::uint64_t trials_per_cell,
                      std::string_view source) {
  // The product in floating point: a grid of many long axes would overflow 64 bits.
  double product = 1.0;
  for (const auto& axis : grid.axes()) product *= static_cast<double>(axis.values.size());
  if (product > static_cast<double>(kMaxGridCells)) {
    std::ostringstream os;
    os << "expected at most " << kMaxGridCells
       << " grid cells (the product of the axes' sizes), got " << product;
    throw InputError({"--delta, --beta, --grid"}, os.str());
  }
  const std::uint64_t cells = grid.cell_count();
  if (trials_per_cell > kMaxTrialsPerSweep / cells) {
    throw InputError({std::string(source)},
                     "expected at most " + std::to_string(kMaxTrialsPerSweep) +
                         " trials per sweep, got " + std::to_string(cells) + " cells x " +
                         std::to_string(trials_per_cell) + " trials");
  }
}

std::size_t SweepGrid::cell_count() const {
  std::size_t n = 1;
  for (const auto& axis : axes_) n *= axis.values.size();
  return n;
}

std::vector<std::size_t> SweepGrid::value_indices(std::size_t cell) const {
  TELOS_CHECK(cell < cell_count(), "cell index out of range");
  std::vector<std::size_t> indices(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    const std::size_t size = axes_[k].values.size();
    indices[k] = cell % size;
    cell /= size;
  }
  return indices;
}

std::vector<Override> SweepGrid::cell(std::size_t cell) const {
  const auto indices = value_indices(cell);
  std::vector<Override> overrides;
  overrides.reserve(axes_.size());
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    overrides.push_back({axes_[k].key, axes_[k].values[indices[k]]});
  }
  return overrides;
}

std::string SweepGrid::to_json() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& axis : axes_) j.push_back({{"key", axis.key}, {"values", axis.values}});
  return j.dump();
}

SweepGrid SweepGrid::from_json(std::string_view json, std::string_view source) {
  SweepGrid grid;
  try {
    const auto j = nlohmann::json::parse(json);
    if (!j.is_array()) throw InputError({std::string(source)}, "grid: expected a JSON array");
    for (const auto& axis : j) {
      grid.add_axis(
          {axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()},
          source);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError({std::string(source)},
                     std::string("grid: expected [{\"key\":…,\"values\":[…]}], ") + e.what());
  }
  return grid;
}

std::vector<std::string> linspace_values(double a, double b, std::size_t n) {
  TELOS_CHECK(n >= 1, "linspace needs n >= 1");
  TELOS_CHECK(std::isfinite(a) && std::isfinite(b), "linspace needs finite ends");
  std::vector<std::string> values;
  values.reserve(n);
  if (n == 1) {
    values.push_back(format_double(a));
    return values;
  }
  const auto last = static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    // Weighted ends rather than a + i*step, so that 0:0.5:11 gives 0.15, not
    // 0.15000000000000002; the ends are taken as given (3a/3 need not round back to a).
    const auto w = static_cast<double>(i);
    const double v = i == 0 ? a : i + 1 == n ? b : (a * (last - w) + b * w) / last;
    values.push_back(format_double(v));
  }
  return values;
}

GridAxis parse_grid_values(std::string_view key, std::string_view spec, std::string_view source) {
  GridAxis axis{std::string(trim(key)), {}};
  if (axis.key.empty()) fail(source, "", "expected key.path=a:b:n or key.path=v1,v2,…");
  const std::string text(trim(spec));
  const std::string got = ", got '" + text + "'";
  if (text.find(':') != std::string::npos) {
    const auto c1 = text.find(':');
    const auto c2 = text.find(':', c1 + 1);
    if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos) {
      fail(source, axis.key, "expected a range a:b:n (three fields)" + got);
    }
    const auto a = parse_number(std::string_view(text).substr(0, c1));
    const auto b = parse_number(std::string_view(text).substr(c1 + 1, c2 - c1 - 1));
    const auto n = parse_count(std::string_view(text).substr(c2 + 1));
    if (!a || !b) fail(source, axis.key, "expected finite numbers a and b in a:b:n" + got);
    if (!n || *n < 1) fail(source, axis.key, "expected a whole number n >= 1 in a:b:n" + got);
    if (*n > kMaxGridCells) {
      fail(source, axis.key,
           "expected n <= " + std::to_string(kMaxGridCells) + " (the most grid cells) in a:b:n" +
               got);
    }
    if (*n == 1 && *a != *b) fail(source, axis.key, "a:b:1 needs a = b" + got);
    axis.values = linspace_values(*a, *b, *n);
    return axis;
  }
  std::size_t begin = 0;
  while (true) {
    const auto comma = text.find(',', begin);
    const auto item = trim(std::string_view(text).substr(
        begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (item.empty()) fail(source, axis.key, "expected a:b:n or a comma list v1,v2,…" + got);
    axis.values.emplace_back(item);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return axis;
}

GridAxis parse_grid_axis(std::string_view text, std::string_view source) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || trim(text.substr(0, eq)).empty()) {
    throw InputError({std::string(source)}, "expected key.path=a:b:n or key.path=v1,v2,…, got '" +
                                                std::string(text) + "'");
  }
  return parse_grid_values(text.substr(0, eq), text.substr(eq + 1), source);
}

}  // namespace telos::scenarios
