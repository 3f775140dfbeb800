#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/parameter_fit.hpp"

namespace telos::scenarios {

/// Where a fit came from, written beside its results.
struct FitProvenance {
  std::string telos_version;
  std::string goals_file;
  std::vector<std::string> log_files;  ///< in the order given; log i is in fold i mod K
  std::uint64_t seed = 1;
};

/// The JSON text of a fit (`telos fit --out`):
/// `{"parameters": {key: value, …}, "loss": {…}, "folds": [{…}, …], "flags": {key: {…}}, …}`.
/// `parameters` is what `apply_fit_file` reads back.
[[nodiscard]] std::string fit_file_json(const models::CrossValidatedFit& fit,
                                        const FitProvenance& provenance);

/// Reads the `parameters` object of the fit file at `path` into `config` (a switch rate makes
/// the transition use it instead of Δ). Throws `telos::InputError` naming the file and the key
/// for a file that cannot be read, is not JSON, has no `parameters` object, names a parameter
/// that cannot be fitted, or gives a value that is not a finite number. The caller validates
/// the result for its goal count.
void apply_fit_file(const std::filesystem::path& path, models::InferenceConfig* config);

}  // namespace telos::scenarios
