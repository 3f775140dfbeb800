#include "telos/scenarios/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>

#include "stored_trials.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/stop_signal.hpp"
#include "telos/scenarios/sweep_grid.hpp"
#include "telos/scenarios/thread_pool.hpp"

namespace telos::scenarios {

namespace {

// What the workers hand to the writer.
struct Mailbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<TrialRecord> finished;
  std::size_t outstanding = 0;  // queued or running trials
  std::optional<InputError> rejected;
  std::atomic<bool> stop{false};
};

}  // namespace

void check_stored_trials(const ResultsDatabase& db, std::size_t cell_count, std::size_t trials) {
  const auto damaged = [&](std::size_t cell, std::size_t trial, const std::string& what) {
    throw InputError({db.path().string()},
                     "the database does not match its sweep of " + std::to_string(cell_count) +
                         " cells x " + std::to_string(trials) + " trials: cell " +
                         std::to_string(cell) + " trial " + std::to_string(trial) + " " + what);
  };
  // Per trial: 0 not stored, 1 stored with an error status, 2 stored and awaiting metrics,
  // 3 stored with metrics.
  std::vector<char> state(cell_count * trials, 0);
  db.for_each_trial([&](std::size_t cell, std::size_t trial, const TrialStatus& status) {
    if (cell >= cell_count || trial >= trials) damaged(cell, trial, "lies outside it");
    state[cell * trials + trial] = status.kind == TrialStatus::Kind::kError ? 1 : 2;
  });
  db.for_each_metric([&](std::size_t cell, std::size_t trial, const std::string& name, double) {
    if (cell >= cell_count || trial >= trials || state[cell * trials + trial] == 0) {
      damaged(cell, trial, "has a metric row ('" + name + "') but no trial row");
    }
    if (state[cell * trials + trial] == 2) state[cell * trials + trial] = 3;
  });
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state[i] == 2) damaged(i / trials, i % trials, "is stored without its metric rows");
  }
}

SweepReport run_sweep(const TrialRunner& runner, const SweepSpec& spec, ResultsDatabase& db,
                      const SweepOptions& options) {
  TELOS_CHECK(spec.trials >= 1, "a sweep needs at least one trial per cell");
  TELOS_CHECK(spec.scenario_hash == runner.scenario_hash(),
              "the sweep spec must name the runner's scenario hash");
  TELOS_CHECK(options.max_batch >= 1, "a batch holds at least one trial");
  db.begin_sweep(spec, options.version);

  const std::size_t cell_count = spec.grid.cell_count();
  const std::size_t trials = spec.trials;
  SweepReport report;
  report.id = spec.id();
  const SweepShard& shard = options.shard;
  TELOS_CHECK(shard.count >= 1 && shard.index >= 1 && shard.index <= shard.count,
              "a shard is K/N with 1 <= K <= N");

  // `stored` marks what is not to run: stored trials and, for a shard, the other shards' ones.
  const std::size_t all = cell_count * trials;
  std::vector<char> stored(all, 0);
  std::vector<std::size_t> missing(cell_count, 0);
  for (std::size_t i = 0; i < all; ++i) {
    if (shard.contains(i / trials, i % trials, trials)) {
      ++missing[i / trials];
      ++report.total;
    } else {
      stored[i] = 1;
    }
  }
  check_stored_trials(db, cell_count, trials);
  for (const auto& [cell, trial] : db.completed_trials()) {
    if (stored[cell * trials + trial]) continue;  // another shard's (a merged file)
    stored[cell * trials + trial] = 1;
    --missing[cell];
    ++report.already_done;
  }
  std::vector<std::vector<Override>> cells(cell_count);
  for (std::size_t c = 0; c < cell_count; ++c) cells[c] = spec.grid.cell(c);

  SweepProgress progress(options.progress_stream, options.progress_style, report.total,
                         report.already_done);
  Mailbox mailbox;
  mailbox.outstanding = report.total - report.already_done;

  auto run_one = [&runner, &cells, &mailbox, &spec](std::size_t cell, std::size_t trial) {
    TrialRecord record{cell, trial, trial_seed(spec.seed, cell, trial), {}, {}};
    std::optional<InputError> rejected;
    bool ran = false;
    if (!mailbox.stop.load() && !core::StopSignal::requested()) {
      ran = true;
      rejected = run_trial_into(runner, cells, record);
    }
    {
      std::lock_guard lock(mailbox.mutex);
      if (rejected) {
        if (!mailbox.rejected) mailbox.rejected = std::move(rejected);
        mailbox.stop = true;
      } else if (ran) {
        mailbox.finished.push_back(std::move(record));
      }
      --mailbox.outstanding;
    }
    mailbox.changed.notify_one();
  };

  {
    ThreadPool pool(options.threads);
    // Whatever ends this scope (a write error included), stop the workers before they outlive
    // the state they use.
    struct StopOnExit {
      Mailbox& mailbox;
      ThreadPool& pool;
      ~StopOnExit() {
        mailbox.stop = true;
        pool.cancel_pending();
      }
    } stop_on_exit{mailbox, pool};

    for (std::size_t i = 0; i < all; ++i) {
      if (!stored[i]) pool.submit([&run_one, i, trials] { run_one(i / trials, i % trials); });
    }

    std::vector<TrialRecord> batch;
    while (true) {
      batch.clear();
      {
        std::unique_lock lock(mailbox.mutex);
        mailbox.changed.wait(lock,
                             [&] { return !mailbox.finished.empty() || mailbox.outstanding == 0; });
        if (mailbox.finished.empty()) break;
        const std::size_t take = std::min(options.max_batch, mailbox.finished.size());
        const auto last = mailbox.finished.begin() + static_cast<std::ptrdiff_t>(take);
        batch.assign(std::make_move_iterator(mailbox.finished.begin()),
                     std::make_move_iterator(last));
        mailbox.finished.erase(mailbox.finished.begin(), last);
      }
      sort_trials(batch);
      db.write_trials(batch);
      count_stored_trials(batch, report, progress, missing, cells);
    }
  }
  progress.finish();
  if (mailbox.rejected) throw *mailbox.rejected;
  report.interrupted = report.already_done + report.ran < report.total;
  return report;
}

}  // namespace telos::scenarios
