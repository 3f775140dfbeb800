// What `telos replay` costs for a 60 s trial of the default scenario (6,000 ticks: the arm starts
// straight up and its wrist keeps hitting the table, so the trial runs to its limit): reading the
// trace back, the page data (the arm's 11 shapes posed per tick, beliefs, paths; references left
// out, they are the planner's cost) and one tick's shapes alone.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "telos/core/csv_trace_writer.hpp"
#include "telos/models/robot/home_pose.hpp"
#include "telos/models/world/scene_shapes.hpp"
#include "telos/scenarios/replay_data.hpp"
#include "telos/scenarios/replay_trace.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace {

namespace ts = telos::scenarios;

struct Fixture {
  ts::Scenario scenario;
  std::string trace_text;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture out;
    out.scenario = ts::load_scenario(TELOS_SOURCE_DIR "/scenarios/paper/task2-joystick.yaml",
                                     {ts::parse_override("robot.start=[0,3.14,3.14,0,0,0]"),
                                      ts::parse_override("trial.time_limit_s=60")});
    const auto path = std::filesystem::temp_directory_path() / "telos-replay-bench-trace.csv";
    {
      const ts::Simulation sim(out.scenario);
      telos::CsvTraceWriter trace(path);
      (void)sim.run(1, &trace);
    }
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    out.trace_text = text.str();
    std::filesystem::remove(path);
    return out;
  }();
  return f;
}

void BM_ReadTrace(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t rows = 0;
  for (auto _ : state) {
    std::istringstream in(f.trace_text);
    rows = ts::read_replay_trace(in, "trace.csv").rows.size();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["rows"] = static_cast<double>(rows);
}
BENCHMARK(BM_ReadTrace)->Unit(benchmark::kMillisecond);

void BM_ReplayData(benchmark::State& state) {
  const Fixture& f = fixture();
  std::istringstream in(f.trace_text);
  const ts::ReplayTrace trace = ts::read_replay_trace(in, "trace.csv");
  const telos::models::CollisionModel model(f.scenario.scene);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto data = ts::replay_data(trace, f.scenario, model, {});
    bytes = data.dump().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["rows"] = static_cast<double>(trace.rows.size());
  state.counters["json_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ReplayData)->Unit(benchmark::kMillisecond);

void BM_ArmShapesOneTick(benchmark::State& state) {
  const telos::models::CollisionModel model(telos::models::Scene{});
  telos::models::ArmState arm;
  arm.q = telos::models::home_joints();
  for (auto _ : state) {
    benchmark::DoNotOptimize(telos::models::arm_shapes(model, arm).data());
  }
}
BENCHMARK(BM_ArmShapesOneTick);

}  // namespace
