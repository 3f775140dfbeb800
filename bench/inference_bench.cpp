// Hot paths of intent inference. Targets (issue 3): all four estimators in one step, n = 4 in
// <= 1 µs and n = 1024 in <= 50 µs; RBII-2 within 2× of a minimal hand-written loop doing the
// same arithmetic; fit-beta on 20 logs × 3000 steps in <= 2 s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/estimator_bank.hpp"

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

void BM_BankStep(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  const Workload w = workload(n);
  const EstimatorBank bank(InferenceConfig{});
  BankState state = bank.make_state(n);
  std::size_t i = 0;
  for (auto _ : st) {
    InferenceInput in = testing::input_of(w.rows[i % w.rows.size()], w.goals);
    in.time_s = 0.1 * static_cast<double>(i);
    bank.step(in, &state);
    benchmark::DoNotOptimize(state.estimators[3].confidence);
    ++i;
  }
  st.SetLabel("all four estimators, one step");
}
BENCHMARK(BM_BankStep)->Arg(2)->Arg(4)->Arg(16)->Arg(256)->Arg(1024);

// Features precomputed: only the estimator's own work is timed.
std::vector<StepFeatures> features_of(const Workload& w) {
  std::vector<StepFeatures> f(w.rows.size());
  for (std::size_t i = 0; i < w.rows.size(); ++i) {
    compute_step_features(testing::input_of(w.rows[i], w.goals), ActionSubspace::kActiveMode,
                          &f[i]);
  }
  return f;
}

void BM_Rbii2Step(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  auto f = features_of(workload(n));
  const RbiiEstimator rbii2 = make_rbii2(InferenceConfig{});
  EstimatorState s;
  rbii2.reset(n, &s);
  std::size_t i = 0;
  for (auto _ : st) {
    StepFeatures& x = f[i % f.size()];
    x.time_s = 0.1 * static_cast<double>(i);
    rbii2.step(x, &s);
    benchmark::DoNotOptimize(s.belief.probabilities().data());
    ++i;
  }
}
BENCHMARK(BM_Rbii2Step)->Arg(4)->Arg(1024);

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

// fit-beta: 20 labelled logs × 3000 steps (5 min each at 10 Hz, a new goal every 10 s), 3 goals,
// β_true = 3; the
// objective's precomputation and the annealing are timed together.
void BM_FitBeta(benchmark::State& st) {
  RandomStream rng(9);
  std::vector<Goal> goals = random_goals(3, rng);
  std::vector<std::vector<testing::SyntheticRow>> logs;
  for (std::size_t k = 0; k < 20; ++k) {
    testing::SyntheticOptions o;
    o.steps = 3000;
    o.speed = 0.05;
    o.beta_true = 3.0;
    o.first_goal = k % 3;
    o.cycle_steps = 100;  // a new goal every 10 s
    logs.push_back(testing::synthetic_log(goals, o, rng));
  }
  double beta = 0.0;
  for (auto _ : st) {
    const InferenceConfig config;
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
    benchmark::DoNotOptimize(beta);
  }
  st.SetLabel("beta* = " + std::to_string(beta));
}
BENCHMARK(BM_FitBeta)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace telos::models
