// `telos study`: the paper's study protocol (§5.4) with simulated subjects — training and a
// β* fit per subject, stage one (teleoperation, four estimators online) and stage two (the same
// trials assisted by rbii-1 and by rbii-2) — into a sweep-format database, then the report
// (tools/study_report.py: report.md, figures, the claims table). See docs/study.md.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "telos/child_process.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/data_file.hpp"
#include "telos/core/input_error.hpp"
#include "telos/plan_cache_option.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/core/stop_signal.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_robustness.hpp"
#include "telos/scenarios/study_runner.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/study_tables.hpp"
#include "telos/scenarios/sweep_progress.hpp"
#include "telos/seed_option.hpp"

namespace {

using telos::InputError;
namespace ts = telos::scenarios;
namespace fs = std::filesystem;

struct StudyArgs {
  std::string study;
  std::string out;
  std::optional<std::uint64_t> seed;
  long long subjects = -1;
  long long tasks = -1;
  long long threads = 0;
  bool report_only = false;
  bool no_report = false;
  std::string python = "/usr/bin/python3";
  std::string report_script;
  std::string progress = "auto";
  bool no_robustness = false;
  std::string report;   // the report's path (default OUT/report.md)
  std::string figures;  // the figures' folder (default OUT/figures)
  std::string format;   // the figures' file format (default png)
  long long dpi = 0;    // the figures' resolution (default 200)
};

/// The command line this process was started with, words separated by spaces (Linux's
/// /proc/self/cmdline), or a canonical reconstruction when it cannot be read.
std::string command_line(const StudyArgs& a) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!raw.empty()) {
    if (raw.back() == '\0') raw.pop_back();
    for (char& c : raw) {
      if (c == '\0') c = ' ';
    }
    return raw;
  }
  std::string c = "telos study " + a.study;
  if (a.seed) c += " --seed " + std::to_string(*a.seed);
  if (a.subjects != -1) c += " --subjects " + std::to_string(a.subjects);
  if (a.tasks != -1) c += " --tasks " + std::to_string(a.tasks);
  return c + " --out " + a.out;
}

/// The binary and build that ran the study: "<the executable, relative to the working
/// directory> (telos <version>, <build type> build)".
std::string build_description() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::string type = TELOS_BUILD_TYPE;
  if (type.empty()) type = "unspecified";
  // Relative to the working directory when below it (no machine path in a committed report).
  std::string shown = "telos";
  if (!ec) {
    shown = exe.filename().string();
    const fs::path cwd = fs::current_path(ec);
    const fs::path rel = ec ? fs::path() : exe.lexically_relative(cwd);
    if (!rel.empty() && *rel.begin() != "..") shown = rel.string();
  }
  return shown + " (telos " + TELOS_VERSION + ", " + type + " build)";
}

/// Runs the report script on the study database; returns its exit status (or -1 when it could
/// not be started).
int run_report(const StudyArgs& args, const fs::path& db, const fs::path& out) {
  std::string script = args.report_script;
  if (script.empty()) {
    const char* env = std::getenv("TELOS_STUDY_REPORT");
    script = env != nullptr && *env != '\0'
                 ? env
                 : telos::data_file("tools/study_report.py", TELOS_STUDY_REPORT_SCRIPT).string();
  }
  std::vector<std::string> argv_s = {args.python, script,  "--db",
                                     db.string(), "--out", out.string()};
  if (!args.report.empty()) argv_s.insert(argv_s.end(), {"--report", args.report});
  if (!args.figures.empty()) argv_s.insert(argv_s.end(), {"--figures", args.figures});
  if (args.no_robustness) argv_s.emplace_back("--no-robustness");
  if (!args.format.empty()) argv_s.insert(argv_s.end(), {"--format", args.format});
  if (args.dpi > 0) argv_s.insert(argv_s.end(), {"--dpi", std::to_string(args.dpi)});
  return telos::cli::run_and_wait(std::move(argv_s));
}

void report_or_fail(const StudyArgs& args, const fs::path& db, const fs::path& out,
                    int* exit_code) {
  const int rc = run_report(args, db, out);
  if (rc == 0) {
    const std::string path = args.report.empty() ? (out / "report.md").string() : args.report;
    std::printf("report: %s\n", path.c_str());
    return;
  }
  std::fprintf(stderr,
               "telos study: the report failed (%s %s exited with %d); the database %s is kept: "
               "fix the cause and run with --report-only\n",
               args.python.c_str(), args.report_script.empty() ? "study_report.py" : "script", rc,
               db.string().c_str());
  *exit_code = 3;
}

void run(const StudyArgs& args, int* exit_code) {
  if (args.out.empty()) throw InputError({"--out"}, "expected an output folder (--out DIR)");
  if (!args.format.empty() && args.format != "png" && args.format != "pdf" &&
      args.format != "svg") {
    throw InputError({"--format"}, "expected png, pdf or svg, got '" + args.format + "'");
  }
  if (args.dpi != 0 && (args.dpi < 10 || args.dpi > 2400)) {
    throw InputError({"--dpi"}, "expected a resolution in [10, 2400] dots per inch");
  }
  const fs::path out(args.out);
  const fs::path db_path = out / "study.db";
  if (args.report_only) {
    if (!fs::exists(db_path)) {
      throw InputError({db_path.string()}, "no study database to report on (run the study first)");
    }
    (void)ts::ResultsDatabase::open_existing(db_path);  // a telos database, or a clear error
    report_or_fail(args, db_path, out, exit_code);
    return;
  }
  if (args.study.empty()) throw InputError({"telos study"}, "expected a STUDY file");
  const ts::ProgressStyle style = ts::parse_progress_style(args.progress);
  if (args.threads < 0) {
    throw InputError({"--threads"}, "expected a whole number >= 0 (0: one per hardware thread)");
  }
  ts::StudyOverrides overrides;
  if (args.seed) overrides.seed = *args.seed;
  if (args.subjects != -1) {
    if (args.subjects < 1) throw InputError({"--subjects"}, "expected a whole number >= 1");
    overrides.subjects_per_cell = static_cast<std::size_t>(args.subjects);
  }
  if (args.tasks != -1) {
    if (args.tasks < 1) throw InputError({"--tasks"}, "expected a whole number >= 1");
    overrides.tasks = static_cast<std::size_t>(args.tasks);
  }
  const ts::StudySpec spec = ts::load_study(args.study, overrides);
  const ts::StudyPlan plan = ts::plan_study(spec);
  if (!args.no_robustness) ts::check_robustness(plan);  // its errors before any trial runs
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError({out.string()}, "cannot create the folder: " + ec.message());
  ts::StudyOptions options;
  options.threads = static_cast<std::size_t>(args.threads);
  options.version = TELOS_VERSION;
  options.progress = style == ts::ProgressStyle::kNone ? nullptr : stderr;
  options.progress_style = style;
  const std::string command = command_line(args);
  ts::StudyReport report;
  const telos::core::StopSignal stop_signal(telos::core::StopPolicy::kBatch);
  {
    // Closed before the report runs, so that the file is complete on disk.
    auto db = ts::ResultsDatabase::open(db_path);
    report = ts::run_study(plan, db, options);
    const ts::StudyTables tables(db);
    tables.set_info("command", command);
    tables.set_info("build", build_description());
  }
  std::printf(
      "study %s: %zu subjects, %zu trials (%zu run by this invocation, %zu subjects already "
      "stored) in %.1f s (%.1f trials/s) into %s\n",
      report.id.c_str(), report.subjects, report.total, report.ran, report.already_done,
      report.seconds, report.seconds > 0 ? static_cast<double>(report.ran) / report.seconds : 0.0,
      db_path.string().c_str());
  if (report.interrupted) {
    std::fprintf(stderr,
                 "telos study: interrupted by a signal; the subjects stored are kept: run the "
                 "same command to resume\n");
    *exit_code = telos::core::StopSignal::requested() ? telos::core::StopSignal::exit_code() : 1;
    return;
  }
  if (!args.no_robustness && !plan.spec.robustness.empty()) {
    const ts::RobustnessReport r = ts::run_robustness(plan, out, options, command);
    std::printf("robustness: %zu runs, %zu trials (%zu run by this invocation) in %.1f s into %s\n",
                r.runs, r.trials, r.ran, r.seconds, (out / "robustness").string().c_str());
  }
  if (telos::core::StopSignal::requested()) {
    std::fprintf(stderr,
                 "telos study: interrupted by a signal during the robustness runs; what is stored "
                 "is kept: run the same command to resume\n");
    *exit_code = telos::core::StopSignal::exit_code();
    return;
  }
  if (!args.no_report) report_or_fail(args, db_path, out, exit_code);
}

void add_study_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<StudyArgs>();
  auto* cmd = app.add_subcommand(
      "study", "the paper's study with simulated subjects: database, figures and claims report");
  cmd->add_option("study", args->study, "study file (YAML, docs/study.md)");
  cmd->add_option("--out", args->out, "output folder: study.db, report.md, figures/")->required();
  cmd->add_option("--seed", args->seed, "study seed (default: the file's)")
      ->check(telos::cli::seed_check());
  cmd->add_option("--subjects", args->subjects,
                  "subjects per group and interface (default: the "
                  "file's counts)");
  cmd->add_option("--tasks", args->tasks, "use only the first N tasks of the file");
  cmd->add_option("--threads", args->threads, "worker threads (default: one per hardware thread)");
  cmd->add_option("--progress", args->progress,
                  "auto (default: a bar on a terminal, else lines), bar, lines or none, on stderr");
  cmd->add_flag("--no-robustness", args->no_robustness,
                "skip the runs of the study file's robustness section and its table");
  cmd->add_flag("--report-only", args->report_only,
                "only (re)write the report from an existing DIR/study.db");
  telos::cli::add_plan_cache_option(cmd);
  cmd->add_flag("--no-report", args->no_report, "run the study, skip the report");
  cmd->add_option("--report", args->report, "write the report here (default DIR/report.md)");
  cmd->add_option("--figures", args->figures, "write the figures here (default DIR/figures)");
  cmd->add_option("--format", args->format, "the figures' format: png (default), pdf or svg");
  cmd->add_option("--dpi", args->dpi, "the figures' resolution (default 200 dots per inch)");
  cmd->add_option("--python", args->python, "the Python interpreter (default /usr/bin/python3)");
  cmd->add_option("--report-script", args->report_script,
                  "the report script (default: tools/study_report.py of the source tree, or "
                  "$TELOS_STUDY_REPORT)");
  cmd->callback([args, exit_code] { run(*args, exit_code); });
}

const bool study_registered = telos::cli::register_command({"study", 45, add_study_command});

}  // namespace
