// `telos sweep` registered with a toy trial runner in place of the scenario files' one, for the
// test copy of the CLI (telos_sweep_cli), which builds command_sweep.cpp but not its
// registration (register_sweep.cpp): any readable file is a "toy scenario" whose hash is its
// content's; keys outside inference.* and assistance.* are unknown.
// For the MPI tests: TELOS_TOY_DELAY_US sleeps that long per trial, and TELOS_TOY_ABORT_AFTER=n
// makes MPI rank 1 abort the whole job (MPI_Abort) when it starts its (n+1)-th trial.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scenarios/sweep/toy_trial_runner.hpp"
#include "telos/command_registry.hpp"
#include "telos/command_sweep.hpp"
#include "telos/core/random_stream.hpp"

#if TELOS_HAVE_MPI
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace telos::scenarios {

namespace {

long long env_number(const char* name, long long fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atoll(text) : fallback;
}

// Aborts the MPI job from rank 1 after `TELOS_TOY_ABORT_AFTER` trials (a worker killed mid-run).
void maybe_abort() {
  static const long long abort_after = env_number("TELOS_TOY_ABORT_AFTER", -1);
  static const long long rank = env_number("OMPI_COMM_WORLD_RANK", -1);
  static std::atomic<long long> started{0};
  if (abort_after < 0 || rank != 1) return;
  if (started.fetch_add(1) < abort_after) return;
  std::fprintf(stderr, "toy: rank 1 aborts the MPI job after %lld trials\n", abort_after);
#if TELOS_HAVE_MPI
  MPI_Abort(MPI_COMM_WORLD, 9);
#endif
  std::_Exit(9);
}

class CheckedToyRunner final : public TrialRunner {
 public:
  explicit CheckedToyRunner(std::string hash)
      : toy_(testing::ToyOptions{
            .hash = std::move(hash),
            .delay = std::chrono::microseconds(env_number("TELOS_TOY_DELAY_US", 0)),
            .paper_metrics = true}) {}
  TrialOutcome run(const std::vector<Override>& cell, std::uint64_t seed) const override {
    maybe_abort();
    for (const auto& o : cell) {
      if (o.path.rfind("inference.", 0) != 0 && o.path.rfind("assistance.", 0) != 0) {
        throw InputError({"--grid " + o.path}, o.path + ": unknown key");
      }
    }
    return toy_.run(cell, seed);
  }
  std::string scenario_hash() const override { return toy_.scenario_hash(); }

 private:
  testing::ToyTrialRunner toy_;
};

std::unique_ptr<TrialRunner> make_toy_trial_runner(const std::filesystem::path& path,
                                                   const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string()}, "cannot open the file for reading");
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  for (const auto& o : overrides) content += "\n" + o.path + "=" + o.value;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(hash_name(content)));
  return std::make_unique<CheckedToyRunner>(hash);
}

const bool sweep_registered =
    cli::register_command({"sweep", 40, [](CLI::App& app, int* code) {
                             cli::add_sweep_command(app, code, make_toy_trial_runner);
                           }});

}  // namespace

}  // namespace telos::scenarios
