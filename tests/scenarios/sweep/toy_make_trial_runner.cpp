// A stand-in for the scenario loader's make_trial_runner, linked only into the test copy of the
// CLI (telos_sweep_cli) while the real one is not in the tree: any readable file is a "toy
// scenario" whose hash is its content's; keys outside inference.* and assistance.* are unknown.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "scenarios/sweep/toy_trial_runner.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::scenarios {

namespace {

class CheckedToyRunner final : public TrialRunner {
 public:
  explicit CheckedToyRunner(std::string hash)
      : toy_(testing::ToyOptions{.hash = std::move(hash), .paper_metrics = true}) {}
  TrialOutcome run(const std::vector<Override>& cell, std::uint64_t seed) const override {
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

}  // namespace

std::unique_ptr<TrialRunner> make_trial_runner(const std::filesystem::path& path,
                                               const std::vector<Override>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string()}, "cannot open the file for reading");
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  for (const auto& o : overrides) content += "\n" + o.path + "=" + o.value;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(hash_name(content)));
  return std::make_unique<CheckedToyRunner>(hash);
}

}  // namespace telos::scenarios
