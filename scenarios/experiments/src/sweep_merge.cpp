#include "telos/scenarios/sweep_merge.hpp"

#include <algorithm>
#include <optional>

#include "stored_trials.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/results_database.hpp"

namespace telos::scenarios {

namespace {

std::string describe_sweep(const SweepSpec& spec) {
  return "sweep " + spec.id() + " (scenario hash " + spec.scenario_hash + ", grid " +
         spec.grid.to_json() + ", " + std::to_string(spec.trials) + " trials per cell, seed " +
         std::to_string(spec.seed) + ")";
}

// One (cell, trial) found in two inputs.
struct Duplicate {
  std::size_t cell = 0;
  std::size_t trial = 0;
  std::size_t first = 0;  // input indices
  std::size_t second = 0;
};

}  // namespace

std::string describe_trial_keys(std::span<const std::pair<std::size_t, std::size_t>> keys,
                                std::size_t shown) {
  std::string out;
  for (std::size_t k = 0; k < keys.size() && k < shown; ++k) {
    if (k > 0) out += ", ";
    out += "cell " + std::to_string(keys[k].first) + " trial " + std::to_string(keys[k].second);
  }
  if (keys.size() > shown) out += " and " + std::to_string(keys.size() - shown) + " more";
  return out;
}

MergeReport merge_databases(const std::filesystem::path& output,
                            std::span<const std::filesystem::path> inputs,
                            const MergeOptions& options) {
  TELOS_CHECK(!inputs.empty(), "a merge needs at least one input");
  TELOS_CHECK(options.max_batch >= 1, "a batch holds at least one trial");
  const auto same_file = [](const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
  };
  for (const auto& in : inputs) {
    if (same_file(in, output)) {
      throw InputError({output.string()}, "the output is also an input; name a new file");
    }
  }

  std::vector<ResultsDatabase> dbs;
  dbs.reserve(inputs.size());
  std::optional<SweepSpec> spec;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    dbs.push_back(ResultsDatabase::open_existing(inputs[k]));
    const auto stored = dbs.back().sweep();
    TELOS_CHECK(stored.has_value(), "open_existing returns a database holding a sweep");
    if (!spec) {
      spec = stored->spec;
    } else if (stored->spec.id() != spec->id() || !(stored->spec == *spec)) {
      throw InputError({inputs[k].string()}, "holds " + describe_sweep(stored->spec) + ", not " +
                                                 describe_sweep(*spec) + " of " +
                                                 inputs[0].string() +
                                                 "; shards of different sweeps cannot be "
                                                 "merged");
    }
  }

  const std::size_t trials = spec->trials;
  const std::size_t all = spec->grid.cell_count() * trials;
  MergeReport report;
  report.id = spec->id();
  report.total = all;

  // Who holds each (cell, trial): an input index, kOutput, or kNobody.
  constexpr std::size_t kNobody = static_cast<std::size_t>(-1);
  constexpr std::size_t kOutput = static_cast<std::size_t>(-2);
  std::vector<std::size_t> owner(all, kNobody);

  std::optional<ResultsDatabase> out;
  if (std::filesystem::exists(output)) {
    out.emplace(ResultsDatabase::open_existing(output, DatabaseAccess::kReadWrite));
    const auto stored = out->sweep();
    if (!(stored->spec == *spec)) {
      throw InputError({output.string()}, "holds " + describe_sweep(stored->spec) + ", not " +
                                              describe_sweep(*spec) +
                                              " of the inputs; use another output file");
    }
    check_stored_trials(*out, spec->grid.cell_count(), trials);
    for (const auto& [cell, trial] : out->completed_trials())
      owner[cell * trials + trial] = kOutput;
  }

  std::vector<Duplicate> duplicates;
  for (std::size_t k = 0; k < dbs.size(); ++k) {
    check_stored_trials(dbs[k], spec->grid.cell_count(), trials);
    for (const auto& [cell, trial] : dbs[k].completed_trials()) {
      if (cell >= spec->grid.cell_count() || trial >= trials) {
        throw InputError({inputs[k].string()}, "holds cell " + std::to_string(cell) + " trial " +
                                                   std::to_string(trial) + ", outside its sweep");
      }
      std::size_t& who = owner[cell * trials + trial];
      if (who == kNobody) {
        who = k;
      } else if (who == kOutput) {
        ++report.already_in_output;
      } else {
        duplicates.push_back({cell, trial, who, k});
      }
    }
  }
  if (!duplicates.empty()) {
    std::string text;
    for (std::size_t d = 0; d < duplicates.size() && d < 8; ++d) {
      const auto& dup = duplicates[d];
      text += (d == 0 ? "" : "; ") + std::string("cell ") + std::to_string(dup.cell) + " trial " +
              std::to_string(dup.trial) + " in " + inputs[dup.first].string() + " and " +
              inputs[dup.second].string();
    }
    if (duplicates.size() > 8) text += " and " + std::to_string(duplicates.size() - 8) + " more";
    throw InputError({"telos merge"}, std::to_string(duplicates.size()) +
                                          " trials are in more than one input (" + text +
                                          "); give each shard once");
  }
  for (std::size_t i = 0; i < all; ++i) {
    if (owner[i] == kNobody) report.missing.emplace_back(i / trials, i % trials);
  }
  if (!report.missing.empty() && !options.allow_incomplete) {
    throw InputError({"telos merge"}, std::to_string(report.missing.size()) + " of " +
                                          std::to_string(all) + " trials of sweep " + report.id +
                                          " are in no input (" +
                                          describe_trial_keys(report.missing) +
                                          "); give every shard, or --allow-incomplete");
  }

  if (!out) out.emplace(ResultsDatabase::open(output));
  out->begin_sweep(*spec, options.version);
  std::vector<TrialRecord> batch;
  for (std::size_t k = 0; k < dbs.size(); ++k) {
    for (auto& record : dbs[k].read_trials()) {
      if (owner[record.cell * trials + record.trial] != k) continue;
      batch.push_back(std::move(record));
      if (batch.size() == options.max_batch) {
        out->write_trials(batch);
        report.written += batch.size();
        batch.clear();
      }
    }
  }
  if (!batch.empty()) {
    out->write_trials(batch);
    report.written += batch.size();
  }
  return report;
}

}  // namespace telos::scenarios
