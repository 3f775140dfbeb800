#include "telos/scenarios/inference_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "telos/core/format_double.hpp"
#include "telos/scenarios/input_bounds.hpp"
#include "telos/scenarios/name_rule.hpp"

namespace telos::scenarios {

Quat read_orientation(const YamlNode& node) {
  const auto q = node.find("orientation");
  const auto rpy = node.find("rpy");
  if (q && rpy) rpy->fail("give either orientation (a quaternion) or rpy, not both");
  if (q) {
    const auto v = q->as_doubles(4);
    const Quat quat(v[0], v[1], v[2], v[3]);
    if (std::abs(quat.norm() - 1.0) > 1e-6) {
      q->fail("expected a unit quaternion [qw, qx, qy, qz], got norm " +
              std::to_string(quat.norm()));
    }
    return quat.normalized();
  }
  if (rpy) {
    const auto v = rpy->as_doubles(3);
    const Quat quat = Eigen::AngleAxisd(v[2], Vec3::UnitZ()) *
                      Eigen::AngleAxisd(v[1], Vec3::UnitY()) *
                      Eigen::AngleAxisd(v[0], Vec3::UnitX());
    return quat.normalized();
  }
  return Quat::Identity();
}

models::Goal read_goal(const YamlNode& node, std::initializer_list<std::string_view> extra_keys) {
  if (!node.is_map()) node.fail("expected a goal: a map with name and position");
  for (const auto& key : node.keys()) {
    const bool known = key == "name" || key == "position" || key == "orientation" || key == "rpy";
    bool extra = false;
    for (const auto e : extra_keys) extra = extra || key == e;
    if (!known && !extra) {
      std::string expected = "name, position, orientation, rpy";
      for (const auto e : extra_keys) expected += ", " + std::string(e);
      node.at(key).fail("unknown key; expected one of: " + expected);
    }
  }
  models::Goal g;
  g.name = read_name(node.at("name"));
  const YamlNode position = node.at("position");
  g.pose.position = position.as_vec3();
  if (g.pose.position.cwiseAbs().maxCoeff() > models::kMaxPositionM) {
    position.fail("expected coordinates within +-" + format_double(models::kMaxPositionM) +
                  " m, got [" + format_double(g.pose.position.x()) + ", " +
                  format_double(g.pose.position.y()) + ", " + format_double(g.pose.position.z()) +
                  "]");
  }
  g.pose.orientation = read_orientation(node);
  return g;
}

std::vector<models::Goal> read_goals(const YamlNode& list,
                                     std::initializer_list<std::string_view> extra_keys) {
  std::vector<models::Goal> goals;
  if (list.size() > kMaxGoals) {
    list.fail("expected at most " + std::to_string(kMaxGoals) + " goals, got " +
              std::to_string(list.size()));
  }
  const auto items = list.elements();
  if (items.empty()) list.fail("expected at least one goal");
  for (const auto& item : items) {
    goals.push_back(read_goal(item, extra_keys));
    for (std::size_t i = 0; i + 1 < goals.size(); ++i) {
      if (goals[i].name == goals.back().name) {
        item.at("name").fail("duplicate goal name '" + goals.back().name + "'");
      }
    }
  }
  return goals;
}

namespace {

bool from_override(const YamlNode& node) { return node.location().file.starts_with("--set "); }

// Which of the two parametrisations of the transition a section's reader skips.
enum class Superseded : std::uint8_t { kNone, kDelta, kSwitchRate };

// Δ per step and the switch rate are two parametrisations of one transition (docs/model.md): a
// section gives one of them. An override (--set, a sweep's grid) of either replaces the other
// when the file gives it; both in the file, or both overridden, is an error.
Superseded superseded_parametrisation(const YamlNode& node) {
  const auto delta = node.find("delta");
  const auto rate = node.find("switch_rate_hz");
  if (!delta || !rate) return Superseded::kNone;
  if (from_override(*rate) && !from_override(*delta)) return Superseded::kDelta;
  if (from_override(*delta) && !from_override(*rate)) return Superseded::kSwitchRate;
  rate->fail("expected either delta (per inference step) or switch_rate_hz (per second), not both");
}

// The value at `key` of the section when the file (or a --set) gives it, else the section.
YamlNode value_or_section(const YamlNode& node, std::string_view key) {
  const auto at = node.find(key);
  return at ? *at : node;
}

// The rate and the moving-average window within input_bounds.hpp's bounds.
void check_size_bounds(const YamlNode& node, const models::InferenceConfig& config) {
  std::ostringstream os;
  if (config.rate_hz > kMaxInferenceRateHz) {
    os << "expected an inference rate of at most " << kMaxInferenceRateHz << " Hz, got "
       << config.rate_hz;
    value_or_section(node, "rate_hz").fail(os.str());
  }
  const double samples = config.window_s * config.rate_hz;
  if (samples > kMaxWindowSamples) {
    os << "expected at most " << kMaxWindowSamples
       << " samples in the moving-average window (window_s * rate_hz), got " << samples;
    value_or_section(node, node.has("window_s") ? "window_s" : "rate_hz").fail(os.str());
  }
}

// Every weight of the prior is representable next to the largest: scaled by the power of two
// that puts the largest in [1, 2) (how the estimators normalise weights whose sum overflows),
// none may vanish. A weight that would is an error, not a goal of probability 0.
void check_prior(const YamlNode& node, const std::vector<double>& prior) {
  if (prior.empty()) return;
  const int exponent = std::ilogb(*std::max_element(prior.begin(), prior.end()));
  for (std::size_t i = 0; i < prior.size(); ++i) {
    if (!(std::ldexp(prior[i], -exponent) > 0.0)) {
      node.at("prior").at(i).fail(
          "expected a weight that is not negligible next to the largest "
          "(their ratio underflows to 0)");
    }
  }
}

}  // namespace

models::InferenceConfig read_inference(const YamlNode& node, std::size_t n_goals) {
  if (!node.is_map()) node.fail("expected a map of inference parameters");
  models::InferenceConfig config;
  const Superseded superseded = superseded_parametrisation(node);
  for (const auto& key : node.keys()) {
    const auto value = node.at(key);
    if ((key == "delta" && superseded == Superseded::kDelta) ||
        (key == "switch_rate_hz" && superseded == Superseded::kSwitchRate)) {
      continue;
    }
    if (key == "switch_rate_hz") {
      config.switch_rate_hz = value.as_double();
    } else if (key == "subspace") {
      config.subspace = *models::parse_action_subspace(value.as_choice({"active-mode", "full"}));
    } else if (key == "prior") {
      config.prior = value.as_doubles(n_goals);
    } else if (const auto p = models::find_inference_parameter(key)) {
      config.*(p->member) = value.as_double();
    } else {
      std::string allowed = "subspace, prior, switch_rate_hz";
      for (const auto& param : models::inference_parameters()) {
        allowed += ", " + std::string(param.key);
      }
      value.fail("unknown key; expected one of: " + allowed);
    }
  }
  if (const auto problem = config.find_problem(n_goals)) {
    // Point at the offending value when the file has it (the node's path names the key, so the
    // message loses its own "inference.<key>: " prefix), else at the section.
    const std::string_view prefix = "inference.";
    const std::string key = problem->key.substr(prefix.size());
    const std::size_t colon = problem->message.find(": ");
    const std::string what =
        colon == std::string::npos ? problem->message : problem->message.substr(colon + 2);
    if (const auto at = node.find(key)) {
      // "inference.prior[3]: ..." names one weight.
      const std::string head = problem->message.substr(0, colon);
      const std::size_t bracket = head.find('[');
      if (at->is_sequence() && bracket != std::string::npos) {
        at->at(static_cast<std::size_t>(std::stoul(head.substr(bracket + 1)))).fail(what);
      }
      at->fail(what);
    }
    throw InputError(node.location(), problem->message + " (the default value)");
  }
  check_size_bounds(node, config);
  check_prior(node, config.prior);
  return config;
}

GoalFile load_goal_file(const std::filesystem::path& path,
                        const std::vector<std::string>& overrides) {
  std::vector<Override> parsed;
  for (const auto& o : overrides) parsed.push_back(parse_override(o));
  const auto root = YamlNode::load_file(path, parsed);
  if (!root.is_map()) root.fail("expected a map with a 'goals' list");
  // A scenario file is a goal file too: its other sections are the scenario loader's to check.
  root.expect_keys({"goals", "inference", "name", "description", "trial", "world", "robot",
                    "interface", "operator", "assistance", "planner"});
  GoalFile out;
  // A full scenario's goals may name the object they grasp.
  out.goals = read_goals(root.at("goals"), {"object"});
  if (const auto section = root.find("inference")) {
    out.config = read_inference(*section, out.goals.size());
  } else if (const auto problem = out.config.find_problem(out.goals.size())) {
    throw InputError(root.at("goals").location(),
                     problem->message +
                         " (the default value; set it in an 'inference' section "
                         "or with --set)");
  }
  return out;
}

}  // namespace telos::scenarios
