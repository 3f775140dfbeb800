#include "telos/scenarios/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of the regularised incomplete beta function, evaluated with the
// modified Lentz method; converges quickly for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double f = kTiny;
  double c = f;
  double d = 0.0;
  for (int k = 1; k < 1000; ++k) {
    double coefficient = 1.0;  // the first partial numerator
    if (k > 1) {
      const int j = k - 1;  // the term d_j of 1 / (1 + d_1 / (1 + d_2 / …))
      if (j % 2 == 1) {
        const double m = (j - 1) / 2;
        coefficient = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      } else {
        const double m = j / 2;
        coefficient = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
      }
    }
    d = 1.0 + coefficient * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + coefficient / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return f;
}

// I_x(a, b), the regularised incomplete beta function. @pre a, b > 0, 0 <= x <= 1.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
  }
  return 1.0 - std::exp(log_front) * beta_continued_fraction(b, a, 1.0 - x) / b;
}

// A number for the terminal table: six significant digits ("0.666667"), "" for none. Not the
// exact round-trip text (`format_double`): a table is read by a person.
std::string six_digits(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string format_precise(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

double student_t_975(std::size_t dof) {
  TELOS_CHECK(dof >= 1, "Student's t needs at least one degree of freedom");
  // P(T > t) = I_{v/(v+t²)}(v/2, 1/2) / 2; find t with P(T > t) = 0.025 by bisection.
  const auto v = static_cast<double>(dof);
  double lo = 0.0;
  double hi = 1000.0;  // P(T > 1000) < 3.2e-4 even for one degree of freedom
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double t = 0.5 * (lo + hi);
    const double upper_tail = 0.5 * incomplete_beta(v / 2.0, 0.5, v / (v + t * t));
    (upper_tail > 0.025 ? lo : hi) = t;
  }
  return 0.5 * (lo + hi);
}

namespace {

// Mean, sd and 95 % half-width of the finite `values`, with `t_975(dof)` giving the t factor.
template <class TFactor>
MetricSummary summarize_with(std::string name, const std::vector<double>& values, TFactor t_975) {
  MetricSummary s;
  s.name = std::move(name);
  s.mean = s.sd = s.half_width = kNaN;
  double sum = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++s.count;
    }
  }
  if (s.count == 0) return s;
  const auto n = static_cast<double>(s.count);
  s.mean = sum / n;
  if (s.count < 2) return s;
  double squares = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  }
  s.sd = std::sqrt(squares / (n - 1.0));
  s.half_width = t_975(s.count - 1) * s.sd / std::sqrt(n);
  return s;
}

}  // namespace

MetricSummary summarize_values(std::string name, const std::vector<double>& values) {
  return summarize_with(std::move(name), values, student_t_975);
}

SweepSummary summarize(const ResultsDatabase& db) {
  auto stored = db.sweep();
  if (!stored) throw InputError({db.path().string()}, "holds no sweep");
  SweepSummary summary;
  summary.sweep = std::move(*stored);
  const auto cells = db.read_cells();

  // Every cell lists every metric, in one order; the metrics stream in once, cell by cell, so
  // memory holds one cell's values at a time.
  const std::vector<std::string> names = db.metric_names();
  std::map<std::string, std::size_t, std::less<>> name_index;
  for (std::size_t m = 0; m < names.size(); ++m) name_index.emplace(names[m], m);
  std::map<std::size_t, double> t_factor;  // memo: one bisection per distinct n
  auto cached_t = [&t_factor](std::size_t dof) {
    auto it = t_factor.find(dof);
    if (it == t_factor.end()) it = t_factor.emplace(dof, student_t_975(dof)).first;
    return it->second;
  };

  summary.cells.resize(cells.size());
  std::vector<std::map<std::string, std::size_t>> statuses(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    summary.cells[c].cell = c;
    summary.cells[c].values = cells[c];
  }
  auto check_cell = [&](std::size_t cell) {
    if (cell >= cells.size()) {
      throw InputError({db.path().string()},
                       "cell " + std::to_string(cell) + " is beyond the sweep's cell count");
    }
  };
  db.for_each_trial([&](std::size_t cell, std::size_t, const TrialStatus& status) {
    check_cell(cell);
    ++summary.cells[cell].trials;
    ++statuses[cell][to_string(status)];
  });
  std::vector<std::vector<double>> columns(names.size());
  std::size_t current = 0;
  auto flush = [&](std::size_t cell) {
    for (std::size_t m = 0; m < names.size(); ++m) {
      summary.cells[cell].metrics.push_back(summarize_with(names[m], columns[m], cached_t));
      columns[m].clear();
    }
  };
  std::vector<char> flushed(cells.size(), 0);
  db.for_each_metric([&](std::size_t cell, std::size_t, const std::string& name, double value) {
    check_cell(cell);
    if (cell != current) {
      flush(current);
      flushed[current] = 1;
      current = cell;
    }
    columns[name_index.find(name)->second].push_back(value);
  });
  if (!cells.empty()) {
    flush(current);  // the last cell streamed (or cell 0 when there were no metrics)
    flushed[current] = 1;
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!flushed[c]) flush(c);  // cells without metrics: every metric with n = 0
    summary.cells[c].statuses.assign(statuses[c].begin(), statuses[c].end());
  }
  return summary;
}

std::vector<std::string> default_summary_metrics() {
  std::vector<std::string> names;
  for (const char* e : {"amnesic", "memory", "rbii-1", "rbii-2"}) {
    names.push_back(std::string(e) + ".correct_confident_pct");
    names.push_back(std::string(e) + ".log_loss");
  }
  for (const char* t : {"task.completed", "task.time_s", "task.mode_switches"}) {
    names.emplace_back(t);
  }
  return names;
}

namespace {

bool selects(std::string_view pattern, std::string_view name) {
  if (pattern == "all") return true;
  if (pattern.ends_with('*')) return name.starts_with(pattern.substr(0, pattern.size() - 1));
  return pattern == name;
}

}  // namespace

SweepSummary select_metrics(SweepSummary summary, const std::vector<std::string>& names,
                            std::string_view source, bool skip_missing) {
  std::vector<std::string> stored;
  for (const auto& cell : summary.cells) {
    if (!cell.metrics.empty()) {
      for (const auto& m : cell.metrics) stored.push_back(m.name);
      break;
    }
  }
  // The stored metrics' positions, in the order the names select them (each at most once).
  std::vector<std::size_t> order;
  for (const auto& pattern : names) {
    bool matched = false;
    for (std::size_t i = 0; i < stored.size(); ++i) {
      if (!selects(pattern, stored[i])) continue;
      matched = true;
      if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
    }
    if (!matched && !skip_missing) {
      std::string known;
      for (const auto& n : stored) known += (known.empty() ? "" : ", ") + n;
      throw InputError({std::string(source)}, "no metric '" + pattern +
                                                  "' in the database; expected 'all', a prefix "
                                                  "ending in '*' or one of: " +
                                                  known);
    }
  }
  for (auto& cell : summary.cells) {
    if (cell.metrics.size() != stored.size()) continue;  // a cell without metrics keeps none
    std::vector<MetricSummary> kept;
    kept.reserve(order.size());
    for (const std::size_t i : order) kept.push_back(std::move(cell.metrics[i]));
    cell.metrics = std::move(kept);
  }
  return summary;
}

std::size_t stored_cell_count(const SweepSummary& summary) {
  return static_cast<std::size_t>(std::count_if(summary.cells.begin(), summary.cells.end(),
                                                [](const CellSummary& c) { return c.trials > 0; }));
}

void print_summary_table(std::ostream& out, const SweepSummary& summary) {
  const auto& spec = summary.sweep.spec;
  const std::size_t stored = stored_cell_count(summary);
  out << "sweep " << summary.sweep.id << "  scenario " << spec.scenario_hash << "  " << stored
      << (stored == 1 ? " cell" : " cells");
  if (stored != spec.grid.cell_count()) out << " (of a grid of " << spec.grid.cell_count() << ")";
  out << " x " << spec.trials << " trials  seed " << spec.seed << "  telos "
      << summary.sweep.version << "  created " << summary.sweep.created << "\n\n";

  std::vector<std::string> header{"cell"};
  for (const auto& axis : spec.grid.axes()) header.push_back(axis.key);
  const std::size_t key_columns = header.size();
  for (const char* h : {"metric", "n", "mean", "95% low", "95% high"}) header.emplace_back(h);

  std::vector<std::vector<std::string>> rows;
  for (const auto& cell : summary.cells) {
    if (cell.trials == 0) continue;
    for (const auto& m : cell.metrics) {
      std::vector<std::string> row{std::to_string(cell.cell)};
      for (const auto& v : cell.values) row.push_back(v.value);
      row.resize(key_columns);
      row.push_back(m.name);
      row.push_back(std::to_string(m.count));
      row.push_back(m.count == 0 ? "-" : six_digits(m.mean));
      row.push_back(m.count < 2 ? "-" : six_digits(m.mean - m.half_width));
      row.push_back(m.count < 2 ? "-" : six_digits(m.mean + m.half_width));
      rows.push_back(std::move(row));
    }
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) width[i] = header[i].size();
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  const std::size_t metric_column = key_columns;
  auto print_row = [&](const std::vector<std::string>& row) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      // Text columns (cell values, metric names) left-aligned, numbers right-aligned.
      const bool left = (i >= 1 && i <= metric_column);
      line += (i == 0 ? "" : "  ") + (left ? row[i] + pad : pad + row[i]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  };
  print_row(header);
  for (const auto& row : rows) print_row(row);

  out << "\nstatuses\n";
  for (const auto& cell : summary.cells) {
    if (cell.trials == 0) continue;
    out << "  cell " << cell.cell << ": " << cell.trials << " trials";
    for (const auto& [status, count] : cell.statuses) out << ", " << count << " " << status;
    out << "\n";
  }
}

void write_summary_csv(std::ostream& out, const SweepSummary& summary) {
  out << "cell";
  for (const auto& axis : summary.sweep.spec.grid.axes()) out << "," << csv_field(axis.key);
  out << ",metric,n,mean,sd,ci95_low,ci95_high\n";
  for (const auto& cell : summary.cells) {
    for (const auto& m : cell.metrics) {
      out << cell.cell;
      for (const auto& v : cell.values) out << "," << csv_field(v.value);
      out << "," << csv_field(m.name) << "," << m.count << "," << format_precise(m.mean) << ","
          << format_precise(m.sd) << "," << format_precise(m.mean - m.half_width) << ","
          << format_precise(m.mean + m.half_width) << "\n";
    }
  }
}

}  // namespace telos::scenarios
