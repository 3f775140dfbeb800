// Hot paths of intent inference. Targets: the bank's estimators in one step, n = 4 in <= 1 µs
// and n = 1024 in <= 50 µs (set for the paper's four; rbii-2-adaptive, which joined later,
// is timed on its own too; 25 µs was asked later, see BM_TranscendentalFloor for why the four
// cannot reach it with bit-identical results); RBII-2 within 2× (later 1.5×) of a minimal
// hand-written loop doing the same arithmetic; fit-beta on 20 logs × 3000 steps in <= 2 s;
// telos fit with two parameters and 5 folds on the same logs in <= 10 s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/parameter_fit.hpp"

namespace telos::models {
namespace {

std::vector<Goal> random_goals(std::size_t n, RandomStream& rng) {
  std::vector<Goal> goals(n);
  for (std::size_t g = 0; g < n; ++g) {
    goals[g].name = "g" + std::to_string(g);
    goals[g].pose.position =
        Vec3(rng.uniform(0.2, 0.6), rng.uniform(-0.4, 0.4), rng.uniform(0.0, 0.4));
  }
  return goals;
}

struct Workload {
  std::vector<Goal> goals;
  std::vector<testing::SyntheticRow> rows;
};

Workload workload(std::size_t n) {
  RandomStream rng(42);
  Workload w;
  w.goals = random_goals(n, rng);
  testing::SyntheticOptions o;
  o.steps = 256;
  o.beta_true = 2.0;
  o.second_goal = n - 1;
  o.change_step = 128;
  w.rows = testing::synthetic_log(w.goals, o, rng);
  return w;
}

// Steps a bank's state over the workload for n = st.range(0) goals; `four` leaves out
// rbii-2-adaptive (the paper's four estimators on the bank's shared features).
void bank_steps(benchmark::State& st, bool four) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const Workload w = workload(n);
  InferenceConfig config;
  if (n == 1) config.delta = 0.0;  // one goal: nothing to switch to
  const EstimatorBank bank(config);
  BankState state = bank.make_state(n);
  std::size_t i = 0;
  for (auto _ : st) {
    InferenceInput in = testing::input_of(w.rows[i % w.rows.size()], w.goals);
    in.time_s = 0.1 * static_cast<double>(i);
    if (four) {
      compute_step_features(in, bank.config().subspace, &state.features);
      for (const EstimatorKind k : {EstimatorKind::kAmnesic, EstimatorKind::kMemory,
                                    EstimatorKind::kRbii1, EstimatorKind::kRbii2}) {
        bank.estimator(k).step(state.features, &state.estimators[static_cast<std::size_t>(k)]);
      }
    } else {
      bank.step(in, &state);
    }
    benchmark::DoNotOptimize(state.estimators[3].confidence);
    ++i;
  }
}

void BM_BankStep(benchmark::State& st) {
  bank_steps(st, false);
  st.SetLabel("all five estimators, one step");
}
BENCHMARK(BM_BankStep)->ArgName("goals")->RangeMultiplier(4)->Range(1, 4096);

void BM_BankStepPaperFour(benchmark::State& st) {
  bank_steps(st, true);
  st.SetLabel("the paper's four estimators, one step");
}
BENCHMARK(BM_BankStepPaperFour)->ArgName("goals")->RangeMultiplier(4)->Range(1, 4096);

// The shared features alone (docs/model.md): a distance and an action angle per goal.
void BM_StepFeatures(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const Workload w = workload(n);
  StepFeatures f;
  std::size_t i = 0;
  for (auto _ : st) {
    compute_step_features(testing::input_of(w.rows[i % w.rows.size()], w.goals),
                          ActionSubspace::kActiveMode, &f);
    benchmark::DoNotOptimize(f.angle.data());
    ++i;
  }
  st.SetLabel("distances and action angles");
}
BENCHMARK(BM_StepFeatures)->ArgName("goals")->RangeMultiplier(4)->Range(1, 4096);

// The libm calls the paper's four estimators cannot avoid per step without changing their
// results in the last bit: n acos (the action angles), 2n log (the RBII-1 and RBII-2
// predictions; the amnesic weights' logs are computed only when read, and no output reads
// them) and 3n exp (the memory, RBII-1 and RBII-2 normalisations), on values of the same
// ranges. A floor for BM_BankStepPaperFour.
void BM_TranscendentalFloor(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  std::vector<double> x(n), y(n), z(n);
  RandomStream rng(5);
  for (double& v : x) v = rng.uniform(-0.999, 0.999);
  for (auto _ : st) {
    for (std::size_t g = 0; g < n; ++g) y[g] = std::acos(x[g]);
    double s = 0.0;
    for (int rep = 0; rep < 3; ++rep) {
      if (rep < 2) {
        for (std::size_t g = 0; g < n; ++g) z[g] = std::log(0.5 * y[g] + 1e-3);
      }
      for (std::size_t g = 0; g < n; ++g) s += std::exp(z[g] - 1.0);
    }
    benchmark::DoNotOptimize(s);
  }
  st.SetLabel("n acos + 2n log + 3n exp");
}
BENCHMARK(BM_TranscendentalFloor)->ArgName("goals")->RangeMultiplier(4)->Range(1, 4096);

// Features precomputed: only the estimator's own work is timed.
std::vector<StepFeatures> features_of(const Workload& w) {
  std::vector<StepFeatures> f(w.rows.size());
  for (std::size_t i = 0; i < w.rows.size(); ++i) {
    compute_step_features(testing::input_of(w.rows[i], w.goals), ActionSubspace::kActiveMode,
                          &f[i]);
  }
  return f;
}

// One estimator stepping over precomputed features for n goals.
void step_estimator(benchmark::State& st, const Estimator& estimator) {
  const auto n = static_cast<std::size_t>(st.range(0));
  auto f = features_of(workload(n));
  EstimatorState s;
  estimator.reset(n, &s);
  std::size_t i = 0;
  for (auto _ : st) {
    StepFeatures& x = f[i % f.size()];
    x.time_s = 0.1 * static_cast<double>(i);
    estimator.step(x, &s);
    benchmark::DoNotOptimize(s.belief.probabilities().data());
    ++i;
  }
}

// rbii-2-adaptive alone on its default grid of 16 β values: O(n K) per step.
void BM_AdaptiveStep(benchmark::State& st) {
  step_estimator(st, AdaptiveRbiiEstimator(InferenceConfig{}));
  st.SetLabel("16 beta values");
}
BENCHMARK(BM_AdaptiveStep)->Arg(4)->Arg(1024);

void BM_Rbii2Step(benchmark::State& st) { step_estimator(st, make_rbii2(InferenceConfig{})); }
BENCHMARK(BM_Rbii2Step)->Arg(4)->Arg(1024);

// RBII-2 with its progress source as well (β_p > 0: a third source, O(n) more per step).
void BM_Rbii2ProgressStep(benchmark::State& st) {
  InferenceConfig c;
  c.progress_beta = 100.0;
  step_estimator(st, make_rbii2(c));
}
BENCHMARK(BM_Rbii2ProgressStep)->Arg(4)->Arg(1024);

// The practical limit: the same arithmetic as RBII-2 in one hand-written pass over flat arrays
// (proximity, a 20-sample ring of angles with running sums, −β ā, the closed-form transition,
// log-sum-exp), with none of the interfaces or checks.
void BM_Rbii2HandLoop(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  auto f = features_of(workload(n));
  const double kappa = 2.0, beta = 1.0, delta = 0.1;
  const std::size_t cap = 20;
  std::vector<double> ring(cap * n, 0.0), sum(n, 0.0), l(n), p(n, 1.0 / n);
  std::size_t count = 0, head = 0;
  const double c = delta / (n - 1.0), a = 1.0 - delta * n / (n - 1.0);
  std::size_t i = 0;
  for (auto _ : st) {
    const StepFeatures& x = f[i % f.size()];
    if (x.action_valid) {
      double* slot = &ring[head * n];
      for (std::size_t g = 0; g < n; ++g) {
        sum[g] += x.angle[g] - (count == cap ? slot[g] : 0.0);
        slot[g] = x.angle[g];
      }
      head = (head + 1) % cap;
      count = count < cap ? count + 1 : cap;
    }
    const double inv = count > 0 ? 1.0 / count : 0.0;
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < n; ++g) {
      l[g] = -kappa * x.distance[g] - beta * sum[g] * inv + std::log(a * p[g] + c);
      m = l[g] > m ? l[g] : m;
    }
    double s = 0.0;
    for (std::size_t g = 0; g < n; ++g) {
      p[g] = std::exp(l[g] - m);
      s += p[g];
    }
    const double ls = std::log(s), is = 1.0 / s;
    for (std::size_t g = 0; g < n; ++g) {
      l[g] = l[g] - m - ls;
      p[g] *= is;
    }
    benchmark::DoNotOptimize(p.data());
    ++i;
  }
}
BENCHMARK(BM_Rbii2HandLoop)->Arg(4)->Arg(1024);

// 20 labelled logs × 3000 steps (5 min each at 10 Hz, a new goal every 10 s), 3 goals, β_true = 3,
// with the inference configuration they are fitted under. The workload is one from which β is
// identifiable: the operator's command is Boltzmann-rational about u_r(true goal) (RBII-2's
// own action model, repulsion of the other goals included), and the configuration is that
// model's: a window of one step (ā is the step's angle), κ = 0 (the operator does not follow
// proximity) and Δ = 0.01 per step (a switch every 100 steps). Fitted with the defaults instead
// (a straight-line operator, a 2 s window lagging each switch, Δ = 0.1) β* comes out at about 2,
// and at 4.2, 2.0 and 1.3 for β_true = 0.5, 3 and 10: a calibration of that model, not β_true.
// Here β* is about 2.8 (and 0.6, 8 for β_true = 0.5, 10; tests/models/inference/beta_fit_test.cpp
// holds the recovery).
struct FitWorkload {
  std::vector<Goal> goals;
  std::vector<std::vector<testing::SyntheticRow>> logs;
  InferenceConfig config;
};

FitWorkload fit_workload() {
  RandomStream rng(9);
  FitWorkload w;
  w.goals = random_goals(3, rng);
  w.config.window_s = 1.0 / w.config.rate_hz;
  w.config.kappa = 0.0;
  w.config.delta = 0.01;
  for (std::size_t k = 0; k < 20; ++k) {
    testing::SyntheticOptions o;
    o.steps = 3000;
    o.speed = 0.05;
    o.beta_true = 3.0;
    o.first_goal = k % 3;
    o.cycle_steps = 100;  // a new goal every 10 s
    o.follow_field = true;
    w.logs.push_back(testing::synthetic_log(w.goals, o, rng));
  }
  return w;
}

// telos fit's library work: features, then β and the switch rate by 5-fold cross-validation
// (5 fold fits, the final fit and the diagnosis profiles), timed together.
void fit_two_parameters(benchmark::State& st, const std::vector<std::string>& keys) {
  const FitWorkload w = fit_workload();
  CrossValidatedFit fit;
  for (auto _ : st) {
    const InferenceConfig& config = w.config;
    LogLossObjective objective(config, w.goals.size());
    for (const auto& log : w.logs) {
      std::vector<StepFeatures> features(log.size());
      std::vector<std::size_t> labels(log.size());
      for (std::size_t i = 0; i < log.size(); ++i) {
        compute_step_features(testing::input_of(log[i], w.goals), config.subspace, &features[i]);
        labels[i] = log[i].true_goal;
      }
      objective.add_log(std::move(features), std::move(labels));
    }
    CrossValidationOptions o;
    o.keys = keys;
    o.folds = 5;
    fit = fit_parameters_cv(objective, o);
    benchmark::DoNotOptimize(std::as_const(fit.fit.loss));  // see BM_FitBeta
  }
  st.SetLabel(keys[0] + " = " + std::to_string(fit.fit.values[0]) + ", " + keys[1] + " = " +
              std::to_string(fit.fit.values[1]) + ", " + std::to_string(fit.evaluations) +
              " evaluations");
}

void BM_FitTwoParametersFiveFolds(benchmark::State& st) {
  fit_two_parameters(st, {"beta", "switch_rate_hz"});
}
BENCHMARK(BM_FitTwoParametersFiveFolds)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same with RBII-2's progress weight instead of β: the objective then runs RBII-2 itself.
void BM_FitProgressTwoParametersFiveFolds(benchmark::State& st) {
  fit_two_parameters(st, {"progress_beta", "switch_rate_hz"});
}
BENCHMARK(BM_FitProgressTwoParametersFiveFolds)->Unit(benchmark::kMillisecond)->Iterations(1);

// fit-beta on the same logs; the objective's precomputation and the annealing are timed together.
void BM_FitBeta(benchmark::State& st) {
  const FitWorkload fw = fit_workload();
  const std::vector<Goal>& goals = fw.goals;
  const auto& logs = fw.logs;
  double beta = 0.0;
  for (auto _ : st) {
    const InferenceConfig& config = fw.config;
    BetaObjective objective(config, goals.size());
    StepFeatures f;
    for (const auto& log : logs) {
      objective.begin_trajectory();
      for (const auto& r : log) {
        compute_step_features(testing::input_of(r, goals), config.subspace, &f);
        objective.add_step(f, r.true_goal);
      }
    }
    RandomStream sa(1);
    const auto fit = fit_beta_annealing(objective, AnnealingOptions{}, sa);
    beta = fit.beta;
    // By const reference: GCC miscompiles the read-write "+m,r" asm of DoNotOptimize(double&)
    // (libbenchmark 1.7.1; google/benchmark#903), and the label then read β* = 0.
    benchmark::DoNotOptimize(std::as_const(beta));
  }
  st.SetLabel("beta* = " + std::to_string(beta));
}
BENCHMARK(BM_FitBeta)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace telos::models
