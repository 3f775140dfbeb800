#include "telos/scenarios/fit_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "telos/core/input_error.hpp"
#include "telos/core/input_file.hpp"

namespace telos::scenarios {

namespace {

nlohmann::ordered_json values_json(std::span<const std::string> keys,
                                   std::span<const double> values) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < keys.size(); ++i) j[keys[i]] = values[i];
  return j;
}

}  // namespace

std::string fit_file_json(const models::CrossValidatedFit& fit, const FitProvenance& p) {
  nlohmann::ordered_json j;
  j["telos_version"] = p.telos_version;
  j["goals_file"] = p.goals_file;
  j["logs"] = p.log_files;
  j["seed"] = p.seed;
  j["estimator"] = std::string(models::estimator_name(fit.estimator));
  j["parameters"] = values_json(fit.keys, fit.fit.values);
  j["loss"] = {{"fitted", fit.fit.loss},
               {"at_defaults", fit.loss_at_base},
               {"held_out_mean", fit.mean_held_out_loss},
               {"held_out_mean_at_defaults", fit.mean_held_out_loss_at_base}};
  j["folds"] = nlohmann::ordered_json::array();
  for (const auto& f : fit.folds) {
    nlohmann::ordered_json fj;
    fj["held_out_logs"] = f.held_out;
    fj["parameters"] = values_json(fit.keys, f.fit.values);
    fj["training_loss"] = f.fit.loss;
    fj["held_out_loss"] = f.held_out_loss;
    fj["held_out_loss_at_defaults"] = f.held_out_loss_at_base;
    j["folds"].push_back(fj);
  }
  for (std::size_t i = 0; i < fit.keys.size(); ++i) {
    const auto& d = fit.diagnosis[i];
    j["flags"][fit.keys[i]] = {{"at_lower_bound", d.at_lower_bound},
                               {"at_upper_bound", d.at_upper_bound},
                               {"flat", d.flat}};
  }
  j["evaluations"] = fit.evaluations;
  return j.dump(2) + "\n";
}

void apply_fit_file(const std::filesystem::path& path, models::InferenceConfig* config) {
  const InputLocation where(path.string());
  const std::string text = read_input_file(path, kMaxConfigFileBytes);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("parameters") || !j["parameters"].is_object()) {
    throw InputError(where, "expected an object with a 'parameters' object, as telos fit writes");
  }
  for (const auto& [key, value] : j["parameters"].items()) {
    if (!models::find_fit_parameter(key)) {
      throw InputError(where, "parameters." + key + ": not a parameter telos fit fits");
    }
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw InputError(where,
                       "parameters." + key + ": expected a finite number, got " + value.dump());
    }
    models::set_fit_parameter(config, key, value.get<double>());
  }
}

}  // namespace telos::scenarios
