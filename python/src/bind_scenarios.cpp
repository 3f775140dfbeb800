// Scenario files (the CLI's strict loader and `--set` overrides), goal files, and one trial run
// with its per-tick trace and summary.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"

namespace py = pybind11;

namespace telos::python {

namespace {

std::vector<scenarios::Override> overrides_of(const std::vector<std::string>& sets) {
  std::vector<scenarios::Override> out;
  for (const auto& s : sets) out.push_back(scenarios::parse_override(s, "--set"));
  return out;
}

/// A trace kept as typed columns (labels copied), to become Python lists after the run.
class ColumnSink final : public TraceSink {
 public:
  using Cell = std::variant<std::monostate, double, std::int64_t, std::string>;

  void begin(std::span<const TraceColumn> columns) override {
    columns_.assign(columns.begin(), columns.end());
    cells_.assign(columns.size(), {});
  }
  void write_row(std::span<const TraceValue> row) override {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::visit(
          [&](const auto& v) {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, std::string_view>) {
              cells_[c].emplace_back(std::string(v));
            } else {
              cells_[c].emplace_back(v);
            }
          },
          row[c]);
    }
  }

  /// {name: list of cells (float, int, str or None)} in column order, and the units.
  py::tuple to_python() const {
    py::dict data;
    py::dict units;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      py::list values(cells_[c].size());
      for (std::size_t r = 0; r < cells_[c].size(); ++r) {
        values[r] = std::visit(
            [](const auto& v) -> py::object {
              using V = std::decay_t<decltype(v)>;
              if constexpr (std::is_same_v<V, std::monostate>) {
                return py::none();
              } else {
                return py::cast(v);
              }
            },
            cells_[c][r]);
      }
      data[py::str(columns_[c].name)] = values;
      units[py::str(columns_[c].name)] = columns_[c].unit;
    }
    return py::make_tuple(data, units);
  }

 private:
  std::vector<TraceColumn> columns_;
  std::vector<std::vector<Cell>> cells_;
};

/// One trial of `scenario` seeded with `seed` (the scenario's `trial.seed` when None): the trace
/// columns, their units, summary.json's text and the status.
py::tuple run_trial(const scenarios::Scenario& scenario, std::optional<std::uint64_t> seed) {
  ColumnSink sink;
  scenarios::TrialResult result;
  scenarios::Scenario s = scenario;
  if (seed) s.trial.seed = *seed;
  {
    py::gil_scoped_release release;
    const scenarios::Simulation sim(s);
    result = sim.run(s.trial.seed, &sink);
  }
  const py::tuple trace = sink.to_python();
  return py::make_tuple(trace[0], trace[1], scenarios::summary_json(s, result, TELOS_VERSION),
                        scenarios::to_string(result.status));
}

}  // namespace

void bind_scenarios(py::module_& m) {
  py::class_<scenarios::Scenario>(m, "Scenario", "A scenario file, read and checked.")
      .def_readonly("name", &scenarios::Scenario::name)
      .def_readonly("description", &scenarios::Scenario::description)
      .def_readonly("source", &scenarios::Scenario::source)
      .def_readonly("content_hash", &scenarios::Scenario::content_hash)
      .def_readonly("inference", &scenarios::Scenario::inference)
      .def_readonly("start", &scenarios::Scenario::start)
      .def_property_readonly("seed", [](const scenarios::Scenario& s) { return s.trial.seed; })
      .def_property_readonly("dt_s", [](const scenarios::Scenario& s) { return s.trial.dt_s; })
      .def_property_readonly("time_limit_s",
                             [](const scenarios::Scenario& s) { return s.trial.time_limit_s; })
      .def_property_readonly("goals",
                             [](const scenarios::Scenario& s) { return s.scene.goal_list(); })
      .def(
          "collision_world",
          [](const scenarios::Scenario& s) { return models::CollisionWorld(s.scene); },
          "The arm in this scenario's scene (table and objects), for collision queries.");
  m.def(
      "load_scenario",
      [](const std::string& path, const std::vector<std::string>& sets) {
        return scenarios::load_scenario(path, overrides_of(sets));
      },
      py::arg("path"), py::arg("sets") = std::vector<std::string>{},
      "Reads and checks a scenario file with `--set`-style overrides ('key.path=value'); "
      "raises InputError with file:line:column.");
  m.def(
      "load_goals",
      [](const std::string& path, const std::vector<std::string>& sets) {
        auto file = scenarios::load_goal_file(path, sets);
        return py::make_tuple(file.goals, file.config);
      },
      py::arg("path"), py::arg("sets") = std::vector<std::string>{},
      "Reads a goal file as `telos infer --goals` does: (goals, InferenceConfig).");
  m.def("run_trial", &run_trial, py::arg("scenario"), py::arg("seed") = py::none(),
        "One trial: (trace columns, units, summary.json text, status).");
}

}  // namespace telos::python
