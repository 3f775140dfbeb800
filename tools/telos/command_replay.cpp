// `telos replay TRACE.csv [--out replay.html] [--scenario FILE] [--set key=value]...` and
// `telos replay --db FILE --cell C --trial T --scenario FILE`: a trial as one self-contained
// 3-D replay page, and with `--frames t1,t2,... --png DIR` still images of chosen times
// (tools/replay/replay_frames.py). See docs/replay.md.
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/child_process.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/data_file.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/replay_data.hpp"
#include "telos/scenarios/replay_page.hpp"
#include "telos/scenarios/replay_source.hpp"
#include "telos/scenarios/trial_summary.hpp"
#include "telos/set_option.hpp"

namespace {

using telos::InputError;
namespace ts = telos::scenarios;
namespace fs = std::filesystem;

struct ReplayArgs {
  std::string trace;
  std::string out;
  std::string scenario;
  std::vector<std::string> sets;
  std::string db;
  long long cell = -1;
  long long trial = -1;
  std::string trial_out;
  std::string frames;
  std::string png;
  bool svg = false;
  bool no_references = false;
  std::string assets = telos::data_file("replay", TELOS_REPLAY_ASSETS).string();
  std::string three_js = TELOS_THREE_JS;
  std::string python = "/usr/bin/python3";
  bool quiet = false;
};

std::vector<double> parse_frames(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::size_t used = 0;
    double t = 0.0;
    try {
      t = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !(t >= 0.0)) {
      throw InputError({"--frames"},
                       "expected times in seconds >= 0 separated by commas, got '" + item + "'");
    }
    out.push_back(t);
    start = comma + 1;
  }
  return out;
}

ts::ReplaySource source_of(const ReplayArgs& a, const std::vector<ts::Override>& overrides,
                           const fs::path& scratch) {
  if (a.db.empty()) {
    if (a.trace.empty()) throw InputError({"telos replay"}, "expected a TRACE.csv or --db FILE");
    std::optional<fs::path> scenario;
    if (!a.scenario.empty()) scenario = a.scenario;
    return ts::locate_replay(a.trace, scenario, overrides);
  }
  if (!a.trace.empty()) throw InputError({"telos replay"}, "give a TRACE.csv or --db, not both");
  if (a.cell < 0 || a.trial < 0) {
    throw InputError({"--db"}, "expected --cell C and --trial T (whole numbers >= 0)");
  }
  if (a.scenario.empty()) {
    throw InputError({"--db"}, "expected --scenario FILE: the sweep's scenario or the study file");
  }
  ts::StoredTrialRequest r;
  r.db = a.db;
  r.cell = static_cast<std::size_t>(a.cell);
  r.trial = static_cast<std::size_t>(a.trial);
  r.scenario = a.scenario;
  r.overrides = overrides;
  r.out = a.trial_out.empty() ? scratch : fs::path(a.trial_out);
  r.version = TELOS_VERSION;
  return ts::rerun_stored_trial(r);
}

void write_frames(const ReplayArgs& a, const nlohmann::json& data, int* exit_code) {
  const auto times = parse_frames(a.frames);
  fs::create_directories(a.png);
  const fs::path data_path = fs::path(a.png) / ".replay-data.json";
  ts::write_file_atomically(data_path, data.dump());
  std::vector<std::string> argv = {a.python,
                                   (fs::path(a.assets) / "replay_frames.py").string(),
                                   data_path.string(),
                                   "--out",
                                   a.png,
                                   "--format",
                                   a.svg ? "svg" : "png",
                                   "--times"};
  for (const double t : times) argv.push_back(std::to_string(t));
  if (a.quiet) argv.emplace_back("--quiet");
  const int rc = telos::cli::run_and_wait(argv);
  fs::remove(data_path);
  if (rc != 0) {
    std::fprintf(stderr,
                 "telos replay: the key frames failed (%s replay_frames.py exited with %d)\n",
                 a.python.c_str(), rc);
    *exit_code = 3;
  }
}

void run(const ReplayArgs& a, int* exit_code) {
  const std::vector<ts::Override> overrides = telos::cli::parse_set_options(a.sets);
  if (!a.frames.empty() && a.png.empty()) throw InputError({"--frames"}, "expected --png DIR too");
  if (a.frames.empty() && !a.png.empty()) {
    throw InputError({"--png"}, "expected --frames t1,t2,... too (the times of the key frames)");
  }
  if (a.svg && a.png.empty()) throw InputError({"--svg"}, "expected --frames and --png DIR too");
  const auto assets = ts::load_replay_assets(a.assets, a.three_js);
  const bool needs_scratch = !a.db.empty() && a.trial_out.empty();
  std::string scratch_template = (fs::temp_directory_path() / "telos-replay-XXXXXX").string();
  const fs::path scratch = needs_scratch && mkdtemp(scratch_template.data()) != nullptr
                               ? fs::path(scratch_template)
                               : fs::path();
  if (needs_scratch && scratch.empty()) {
    throw InputError({scratch_template}, "cannot make a scratch folder for the re-run trial");
  }
  try {
    const ts::ReplaySource source = source_of(a, overrides, scratch);
    const nlohmann::json data = ts::replay_data_of(source, !a.no_references);
    const fs::path out = !a.out.empty() ? fs::path(a.out)
                         : a.db.empty() ? source.trace.parent_path() / "replay.html"
                                        : fs::path("replay.html");
    ts::write_file_atomically(out, ts::replay_html(assets, data));
    for (const auto& v : source.replaced) {
      std::fprintf(stderr, "telos replay: --set %s=%s replaces the stored trial's %s=%s\n",
                   v.key.c_str(), v.given.c_str(), v.key.c_str(), v.stored.c_str());
    }
    if (!a.quiet) std::printf("wrote %s (%s)\n", out.c_str(), source.title.c_str());
    if (!a.frames.empty()) write_frames(a, data, exit_code);
  } catch (...) {
    if (!scratch.empty()) fs::remove_all(scratch);
    throw;
  }
  if (!scratch.empty()) fs::remove_all(scratch);
}

const bool replay_registered = telos::cli::register_command(
    {"replay", 15, [](CLI::App& app, int* exit_code) {
       auto a = std::make_shared<ReplayArgs>();
       auto* cmd = app.add_subcommand("replay", "a trial as a 3-D replay page (docs/replay.md)");
       cmd->add_option("trace", a->trace, "a trace.csv of telos run or telos hil");
       cmd->add_option("--out", a->out, "the page (default: replay.html beside the trace)");
       cmd->add_option("--scenario", a->scenario,
                       "the scenario (default: summary.json's source); with --db the sweep's "
                       "scenario or the study file");
       telos::cli::add_set_option(cmd, &a->sets,
                                  "the run's overrides; with a study's --db, what-if values");
       cmd->add_option("--db", a->db, "a sweep or study database: re-run one of its trials");
       cmd->add_option("--cell", a->cell, "with --db: the cell");
       cmd->add_option("--trial", a->trial, "with --db: the trial within the cell");
       cmd->add_option("--trial-out", a->trial_out,
                       "with --db: keep the re-run trace here (default: a scratch folder)");
       cmd->add_option("--frames", a->frames, "times (s) of key frames, e.g. 0.5,2,10");
       cmd->add_option("--png", a->png, "the folder of the key frames (300 dpi PNG)");
       cmd->add_flag("--svg", a->svg, "key frames as SVG instead of PNG");
       cmd->add_flag("--no-references", a->no_references, "do not plan the reference paths");
       cmd->add_option("--assets", a->assets,
                       "the folder of replay.html, replay.js, replay_frames.py");
       cmd->add_option("--three-js", a->three_js, "three.js to inline (Debian's libjs-three)");
       cmd->add_option("--python", a->python,
                       "the Python for key frames (default /usr/bin/python3)");
       cmd->add_flag("--quiet", a->quiet, "print nothing on success");
       cmd->callback([a, exit_code] { run(*a, exit_code); });
     }});

}  // namespace
