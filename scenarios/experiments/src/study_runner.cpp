#include "telos/scenarios/study_runner.hpp"

#include <chrono>
#include <exception>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>

#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/parameter_fit.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/shared_references.hpp"
#include "telos/core/stop_signal.hpp"
#include "telos/scenarios/thread_pool.hpp"

namespace telos::scenarios {

namespace {

using Clock = std::chrono::steady_clock;

struct TrainingResult {
  SubjectFit fit;
  std::vector<TrialRecord> records;
};

struct TestResult {
  std::vector<TrialRecord> records;
  std::vector<double> cross;  // stage-one log-loss under each subject's fit
  std::size_t trajectories = 0;
};

TrialRecord record_of(std::size_t cell, const StudyTrial& t, const TrialResult& r) {
  return {cell, 0, t.seed, r.status, r.metric_list()};
}

// The scenario of `trial` with the subject's fitted values applied (none: the file's).
Scenario scenario_of(const StudyPlan& plan, std::size_t trial, const SubjectFit* fit) {
  return fit ? plan.scenario(trial, fit->beta_star, fit->parameters)
             : plan.scenario(trial, std::nullopt);
}

void add_trajectory(const CapturedTrial& c, models::BetaObjective* objective) {
  objective->begin_trajectory();
  for (std::size_t k = 0; k < c.features.size(); ++k) {
    objective->add_step(c.features[k], c.labels[k]);
  }
}

// Every `training.fit` parameter by parameter_fit's search (coarse grid, then annealing from
// its best point) on all of the subject's training logs.
SubjectFit fit_several(const models::LogLossObjective& logs, const StudyTraining& training,
                       RandomStream& rng) {
  std::vector<std::size_t> all(logs.log_count());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const models::AnnealingSchedule schedule{training.annealing.iterations,
                                           training.annealing.initial_temperature,
                                           training.annealing.final_temperature};
  const auto found = models::fit_parameter_values(logs, training.fit, all, schedule, rng);
  SubjectFit fit;
  fit.beta_star = logs.base().beta;  // the loader requires beta in the list; kept if it is not
  for (std::size_t k = 0; k < training.fit.size(); ++k) {
    if (training.fit[k] == "beta") {
      fit.beta_star = found.values[k];
    } else {
      fit.parameters.emplace(training.fit[k], found.values[k]);
    }
  }
  fit.fit_log_loss = found.loss;
  fit.default_log_loss = logs.mean_log_loss(logs.base(), all);
  fit.evaluations = found.evaluations;
  fit.trajectories = logs.log_count();
  return fit;
}

TrainingResult train(const StudyPlan& plan, std::size_t subject, SharedReferences& shared) {
  TrainingResult out;
  const StudyTraining& training = plan.spec.training;
  std::optional<models::BetaObjective> objective;
  std::optional<models::LogLossObjective> logs;  // only when more than β is fitted
  double default_beta = 1.0;
  for (const std::size_t index : plan.training_trials[subject]) {
    const auto sim_ptr = shared.simulation(scenario_of(plan, index, nullptr));
    const Simulation& sim = *sim_ptr;
    if (!objective) {
      const std::size_t n_goals = sim.scenario().scene.goal_list().size();
      objective.emplace(sim.scenario().inference, n_goals);
      if (!training.fits_beta_only()) logs.emplace(sim.scenario().inference, n_goals);
      default_beta = sim.scenario().inference.beta;
    }
    CapturedTrial c = run_captured(sim, plan.trials[index].seed);
    add_trajectory(c, &*objective);
    out.records.push_back(record_of(index, plan.trials[index], c.result));
    if (logs && !c.features.empty()) logs->add_log(std::move(c.features), std::move(c.labels));
  }
  const std::string& id = plan.subjects[subject].id;
  if (!objective || objective->trajectory_count() == 0) {
    throw std::runtime_error("subject " + id + ": no training trial had an inference step");
  }
  // The fit's stream is the subject's own: nothing about another subject reaches it.
  RandomStream rng = RandomStream::derive(plan.spec.seed, "study-beta-fit:" + id, 0);
  if (logs) {
    out.fit = fit_several(*logs, training, rng);
    return out;
  }
  const auto fit = models::fit_beta_annealing(*objective, training.annealing, rng);
  out.fit.beta_star = fit.beta;
  out.fit.fit_log_loss = fit.mean_log_loss;
  out.fit.default_log_loss = objective->mean_log_loss(default_beta);
  out.fit.evaluations = fit.evaluations;
  out.fit.trajectories = objective->trajectory_count();
  return out;
}

// RBII-2's configuration `base` with subject fit `fit`'s values.
models::InferenceConfig with_fit(models::InferenceConfig base, const SubjectFit& fit) {
  base.beta = fit.beta_star;
  for (const auto& [key, value] : fit.parameters) models::set_fit_parameter(&base, key, value);
  return base;
}

TestResult test(const StudyPlan& plan, std::size_t subject, const std::vector<SubjectFit>& fits,
                SharedReferences& shared) {
  TestResult out;
  std::vector<std::optional<models::LogLossObjective>> per_task(plan.spec.tasks.size());
  for (const std::size_t index : plan.test_trials[subject]) {
    const StudyTrial& t = plan.trials[index];
    const auto sim_ptr = shared.simulation(scenario_of(plan, index, &fits[subject]));
    const Simulation& sim = *sim_ptr;
    if (t.stage == StudyStage::kTeleop) {
      auto& objective = per_task[*t.task];
      if (!objective) {
        objective.emplace(sim.scenario().inference, sim.scenario().scene.goal_list().size());
      }
      CapturedTrial c = run_captured(sim, t.seed);
      out.records.push_back(record_of(index, t, c.result));
      if (!c.features.empty()) objective->add_log(std::move(c.features), std::move(c.labels));
    } else {
      out.records.push_back(record_of(index, t, sim.run(t.seed)));
    }
  }
  for (const auto& o : per_task) {
    if (o) out.trajectories += o->log_count();
  }
  out.cross.resize(fits.size(), std::numeric_limits<double>::quiet_NaN());
  if (out.trajectories == 0) return out;
  for (std::size_t j = 0; j < fits.size(); ++j) {
    double sum = 0.0;
    for (const auto& o : per_task) {
      if (!o || o->log_count() == 0) continue;
      std::vector<std::size_t> all(o->log_count());
      std::iota(all.begin(), all.end(), std::size_t{0});
      sum +=
          static_cast<double>(o->log_count()) * o->mean_log_loss(with_fit(o->base(), fits[j]), all);
    }
    out.cross[j] = sum / static_cast<double>(out.trajectories);
  }
  return out;
}

/// Thrown by a job that does not start because a `StopSignal` asked to stop.
struct Interrupted {};

/// Runs `job(i)` for every i in `which` on `pool`; `done(i, result)` is called on this thread in
/// the order of `which`, as each result is ready. The first exception stops the rest.
template <class Result, class Job, class Done>
void run_ordered(ThreadPool& pool, const std::vector<std::size_t>& which, Job job, Done done) {
  std::vector<std::shared_ptr<std::promise<Result>>> promises;
  std::vector<std::future<Result>> futures;
  for (std::size_t k = 0; k < which.size(); ++k) {
    promises.push_back(std::make_shared<std::promise<Result>>());
    futures.push_back(promises.back()->get_future());
  }
  for (std::size_t k = 0; k < which.size(); ++k) {
    pool.submit([p = promises[k], i = which[k], &job] {
      try {
        if (core::StopSignal::requested()) throw Interrupted{};
        p->set_value(job(i));
      } catch (...) {
        p->set_exception(std::current_exception());
      }
    });
  }
  try {
    for (std::size_t k = 0; k < which.size(); ++k) done(which[k], futures[k].get());
  } catch (...) {
    pool.cancel_pending();
    pool.wait_idle();
    throw;
  }
}

}  // namespace

CapturedTrial run_captured(const Simulation& sim, std::uint64_t seed) {
  CapturedTrial out;
  auto ctx = sim.make_context(seed);
  constexpr auto kRbii2 = static_cast<std::size_t>(models::EstimatorKind::kRbii2);
  TrialHooks hooks;
  // After every tick: the features and the label of each new RBII-2 step.
  hooks.after_tick = [&out](const Context<SimState>& c) {
    const EstimationState& s = c.state().estimation;
    if (s.records[kRbii2].size() > out.features.size()) {
      out.features.push_back(s.bank.features);
      out.labels.push_back(s.records[kRbii2].back().true_goal);
    }
  };
  out.result = sim.run(ctx, seed, hooks);
  return out;
}

SubjectFit fit_subject(const StudyPlan& plan, std::size_t subject) {
  SharedReferences shared;
  return train(plan, subject, shared).fit;
}

StudyReport run_study(const StudyPlan& plan, ResultsDatabase& db, const StudyOptions& options) {
  const auto start = Clock::now();
  StudyReport report;
  report.id = plan.sweep.id();
  report.subjects = plan.subjects.size();
  report.total = plan.trials.size();
  if (const auto stored = db.sweep(); stored && stored->id != report.id) {
    throw InputError({db.path().string()},
                     "holds sweep " + stored->id + " (scenario hash " + stored->spec.scenario_hash +
                         ", seed " + std::to_string(stored->spec.seed) + "), not this study's " +
                         report.id + " (hash " + plan.sweep.scenario_hash + ", seed " +
                         std::to_string(plan.sweep.seed) +
                         "); use another --out or remove the file");
  }
  SharedReferences shared;
  ThreadPool pool(options.threads);
  const std::size_t n = plan.subjects.size();
  std::vector<std::size_t> everyone(n);
  for (std::size_t i = 0; i < n; ++i) everyone[i] = i;

  std::size_t finished = 0;  // trials run by this invocation
  SweepProgress bar(options.progress, options.progress_style, plan.trials.size(), 0);
  const bool lines = bar.style() == ProgressStyle::kLines;
  const auto progress = [&](const char* what, std::size_t subject, std::size_t of,
                            std::size_t trials) {
    if (!lines) {
      bar.trials_stored(trials);
      return;
    }
    if (options.progress == nullptr) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double rate = elapsed > 0 ? static_cast<double>(finished) / elapsed : 0.0;
    // The ETA as the bar computes it: the trials not yet run at this run's rate.
    const double left =
        static_cast<double>(plan.trials.size() - std::min(plan.trials.size(), finished));
    std::fprintf(options.progress,
                 "study: %s %zu/%zu (%s): %zu trials run, %.1f trials/s, ETA %s\n", what, subject,
                 of, plan.subjects[subject - 1].id.c_str(), finished, rate,
                 format_duration(rate > 0 ? left / rate : -1.0).c_str());
    std::fflush(options.progress);
  };

  // The stages; a stop request ends them once the subjects already started are stored.
  const auto stages = [&] {
    // Training and the fits: every subject, always (cheap, and the cells record β*).
    std::vector<TrainingResult> training(n);
    run_ordered<TrainingResult>(
        pool, everyone, [&](std::size_t i) { return train(plan, i, shared); },
        [&](std::size_t i, TrainingResult r) {
          finished += r.records.size();
          training[i] = std::move(r);
          progress("trained subject", i + 1, n, training[i].records.size());
        });
    std::vector<SubjectFit> fits(n);
    std::vector<double> betas(n);
    for (std::size_t i = 0; i < n; ++i) {
      fits[i] = training[i].fit;
      betas[i] = fits[i].beta_star;
    }

    std::vector<std::vector<Override>> cells;
    cells.reserve(plan.trials.size());
    for (std::size_t c = 0; c < plan.trials.size(); ++c) {
      const SubjectFit& fit = fits[plan.trials[c].subject];
      cells.push_back(plan.cell(c, fit.beta_star, fit.parameters));
    }
    db.begin_sweep(plan.sweep, options.version, cells);
    const StudyTables tables(db);
    std::set<std::pair<std::size_t, std::size_t>> stored;
    for (const auto& key : db.completed_trials()) stored.insert(key);
    const auto write_new = [&](const std::vector<TrialRecord>& records) {
      std::vector<TrialRecord> fresh;
      for (const auto& r : records) {
        if (!stored.count({r.cell, r.trial})) fresh.push_back(r);
      }
      if (!fresh.empty()) db.write_trials(fresh);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const auto& id = plan.subjects[i].id;
      if (const auto fit = tables.read_subject(id)) {
        if (!(*fit == training[i].fit)) {
          throw InputError({db.path().string()},
                           "subject " + id +
                               ": the stored fit (beta* or another training.fit value) differs "
                               "from this run's (another telos build made the file); use another "
                               "--out or remove the file");
        }
      }
      write_new(training[i].records);
      if (!tables.read_subject(id)) tables.write_subject(plan, i, training[i].fit);
    }
    training.clear();

    // Stages one and two, subject by subject.
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < n; ++i) {
      if (tables.has_cross(plan.subjects[i].id)) {
        ++report.already_done;
      } else {
        todo.push_back(i);
      }
    }
    run_ordered<TestResult>(
        pool, todo, [&](std::size_t i) { return test(plan, i, fits, shared); },
        [&](std::size_t i, TestResult r) {
          finished += r.records.size();
          write_new(r.records);
          tables.write_cross(plan, i, betas, r.cross, r.trajectories);
          progress("subject", i + 1, n, r.records.size());
        });
  };
  try {
    stages();
  } catch (const Interrupted&) {
    report.interrupted = true;
  }
  if (!lines) {
    // Subjects stored before this run count as done for the bar.
    if (!report.interrupted) {
      bar.trials_stored(plan.trials.size() - std::min(plan.trials.size(), finished));
    }
    bar.finish();
  }
  report.ran = finished;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace telos::scenarios
