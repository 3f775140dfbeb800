// `telos infer`: runs the intent estimators over a recorded teleoperation log.
#include <cstdio>
#include <memory>
#include <string>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/scenarios/log_inference.hpp"
#include "telos/scenarios/yaml_node.hpp"
#include "telos/set_option.hpp"

namespace telos::cli {

namespace {

struct InferOptions {
  scenarios::LogInferenceRequest request;
  std::string out;
  std::string summary;
  std::string columns;
  std::string interface;
};

void run_infer(InferOptions o) {
  if (!o.columns.empty()) o.request.columns = models::parse_column_mappings(o.columns);
  if (!o.interface.empty()) {
    o.request.interface = models::parse_interface_kind(o.interface);
    if (!o.request.interface) {
      throw InputError(InputLocation("--interface"),
                       "expected joystick or sip-n-puff, got '" + o.interface + "'");
    }
  }
  const scenarios::LogInference inference = scenarios::infer_log(o.request, !o.out.empty());
  scenarios::SummaryProvenance provenance;
  provenance.command = command_line();
  for (const auto& s : o.request.overrides)
    provenance.overrides.push_back(scenarios::parse_override(s));
  const std::string summary =
      scenarios::infer_summary_json(o.request, inference, provenance, TELOS_VERSION);
  // Everything is computed; only now do files appear, both or neither.
  OutputSet outputs;
  if (!o.out.empty()) outputs.write(o.out, inference.beliefs_csv);
  if (!o.summary.empty()) outputs.write(o.summary, summary);
  outputs.commit();
  const models::TeleopLog& log = inference.log;
  std::printf("%zu steps%s, %zu goals, %zu estimators%s\n", log.rows.size(),
              log.format == models::LogFormat::kTrace ? " (a trace's inference ticks)" : "",
              inference.goal_file.goals.size(), models::kEstimatorCount,
              log.has_goal ? "" : " (no 'goal' column: no metrics)");
  std::fputs(scenarios::infer_table(inference).c_str(), stdout);
}

void add_infer(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<InferOptions>();
  auto* cmd = app.add_subcommand(
      "infer", "run the intent estimators over a recorded teleoperation log or trace (CSV)");
  cmd->add_option("--goals", options->request.goals_file,
                  "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("log", options->request.log_file,
                  "teleoperation log or telos trace.csv, one inference step per row")
      ->required();
  cmd->add_option("--out", options->out, "write each step's beliefs here (CSV)");
  cmd->add_option("--summary", options->summary,
                  "write the summary here (JSON, the layout of run's summary.json)");
  cmd->add_option("--params", options->request.params,
                  "apply the fitted parameters of this fit file (JSON from telos fit)");
  cmd->add_option("--columns", options->columns,
                  "read log columns from other CSV columns: name=column,... (e.g. x=pos_x)");
  cmd->add_option("--interface", options->interface,
                  "the interface of the recording, for the summary: joystick or sip-n-puff");
  telos::cli::add_set_option(cmd, &options->request.overrides, "override a goal-file value");
  cmd->callback([options] { run_infer(*options); });
}

const bool infer_registered = register_command({"infer", 20, add_infer});

}  // namespace

}  // namespace telos::cli
