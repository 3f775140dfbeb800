// Reading a scenario file, alone: what `telos run` spends between `main` and "scenario loaded"
// (bench/startup_bench.cpp times the whole process). For the default scenario and for the
// largest scenario file the paper's study runs, split into the YAML parse, the content hash
// (yaml-cpp's emitter) and the whole load with every check; and the study file itself.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/scenario_file.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace {

std::string paper(const char* file) {
  return std::string(TELOS_SOURCE_DIR) + "/scenarios/paper/" + file;
}

// The default scenario (tools/run-default.sh) and the study's largest scenario file.
constexpr const char* kFiles[] = {"task2-joystick.yaml", "training-sip-n-puff.yaml"};

/// `load_scenario`: read, parse, hash, check every key and value, the start's collision check.
void BM_LoadScenario(benchmark::State& state) {
  const std::string path = paper(kFiles[state.range(0)]);
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) {
    auto scenario = telos::scenarios::load_scenario(path);
    benchmark::DoNotOptimize(scenario.name.data());
  }
}
BENCHMARK(BM_LoadScenario)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// A study trial's overrides (tools/telos study): its goal, assistance, the subject's operator
// keys and fitted beta.
const std::vector<telos::scenarios::Override> kTrialOverrides = {
    {"assistance.estimator", "rbii-2"},
    {"operator.intent.change_probability", "0"},
    {"operator.model", "correlated"},
    {"operator.params.beta_true", "3.7"},
    {"operator.params.tremor_sd", "0.021"},
    {"operator.params.reaction_delay_s", "0.19"},
    {"operator.params.correlation_time_s", "0.8"},
    {"inference.beta", "2.5"},
};

/// A study trial's scenario the way it was made before: `load_scenario` with its overrides.
void BM_TrialScenarioLoaded(benchmark::State& state) {
  const std::string path = paper(kFiles[state.range(0)]);
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) {
    auto scenario = telos::scenarios::load_scenario(path, kTrialOverrides);
    benchmark::DoNotOptimize(scenario.name.data());
  }
}
BENCHMARK(BM_TrialScenarioLoaded)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

/// The same scenario from the file read and parsed once (`ScenarioFile`), as a study makes it.
void BM_TrialScenarioFromParsedFile(benchmark::State& state) {
  const telos::scenarios::ScenarioFile file(paper(kFiles[state.range(0)]));
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) {
    auto scenario = file.scenario(kTrialOverrides);
    benchmark::DoNotOptimize(scenario.name.data());
  }
}
BENCHMARK(BM_TrialScenarioFromParsedFile)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

/// The file read and parsed by yaml-cpp, with the duplicate-key check, nothing more.
void BM_ParseScenarioYaml(benchmark::State& state) {
  const std::string path = paper(kFiles[state.range(0)]);
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) {
    const auto root = telos::scenarios::YamlNode::load_file(path);
    benchmark::DoNotOptimize(root.is_map());
  }
}
BENCHMARK(BM_ParseScenarioYaml)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

/// The scenario's content hash of a parsed document: yaml-cpp emits it, FNV-1a hashes the text.
void BM_ScenarioContentHash(benchmark::State& state) {
  const auto root = telos::scenarios::YamlNode::load_file(paper(kFiles[state.range(0)]));
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(root.content_hash());
}
BENCHMARK(BM_ScenarioContentHash)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

/// The study file (`telos study`'s first read; the scenario files it names are not read).
void BM_LoadStudy(benchmark::State& state) {
  const std::string path = paper("study.yaml");
  for (auto _ : state) {
    auto spec = telos::scenarios::load_study(path);
    benchmark::DoNotOptimize(spec.content_hash.data());
  }
}
BENCHMARK(BM_LoadStudy)->Unit(benchmark::kMicrosecond);

}  // namespace
