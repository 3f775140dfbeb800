// Goals, the inference configuration, the estimator bank step by step, and batch inference over
// a whole log (numpy in, numpy out; the rows loop in C++).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/operator/control_mode.hpp"
#include "telos/models/world/goal.hpp"

namespace py = pybind11;

namespace telos::python {

namespace {

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

const InputLocation kPython("python");

/// A pose from 3 values (x, y, z: identity orientation) or 7 (x, y, z, qw, qx, qy, qz).
Pose pose_from(const double* v, py::ssize_t n) {
  Pose p;
  p.position = Vec3(v[0], v[1], v[2]);
  if (n == 7) p.orientation = Quat(v[3], v[4], v[5], v[6]).normalized();
  return p;
}

/// A twist from 3 values (linear; no rotation) or 6 ([v; w]).
Twist twist_from(const double* v, py::ssize_t n) {
  Twist u = Twist::Zero();
  for (py::ssize_t i = 0; i < n; ++i) u[i] = v[i];
  return u;
}

models::ControlMode mode_from(const std::string& name) {
  const auto mode = models::parse_control_mode(name);
  if (!mode) throw InputError(kPython, "mode: unknown control mode '" + name + "'");
  return *mode;
}

void require_finite(const double* v, py::ssize_t n, const std::string& what) {
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) throw InputError(kPython, what + ": expected finite numbers");
  }
}

/// `config` with the entries of `values` set: numeric parameters by key, "subspace" by name,
/// "prior" as a list, "switch_rate_hz" as a number or None.
models::InferenceConfig config_with(models::InferenceConfig config, const py::dict& values) {
  for (const auto& [k, v] : values) {
    const auto key = py::cast<std::string>(k);
    if (key == "subspace") {
      const auto s = models::parse_action_subspace(py::cast<std::string>(v));
      if (!s) throw InputError(kPython, "inference.subspace: expected active-mode or full");
      config.subspace = *s;
    } else if (key == "prior") {
      config.prior = py::cast<std::vector<double>>(v);
    } else if (key == "switch_rate_hz") {
      config.switch_rate_hz = py::cast<std::optional<double>>(v);
    } else if (const auto p = models::find_inference_parameter(key)) {
      config.*(p->member) = py::cast<double>(v);
    } else {
      throw InputError(kPython, "inference." + key + ": unknown key");
    }
  }
  return config;
}

models::InferenceConfig config_from(const py::object& config) {
  if (config.is_none()) return {};
  if (py::isinstance<py::dict>(config)) return config_with({}, config.cast<py::dict>());
  return config.cast<models::InferenceConfig>();
}

/// One bank with its own state, stepped from Python.
class PyEstimatorBank {
 public:
  PyEstimatorBank(std::vector<models::Goal> goals, const models::InferenceConfig& config)
      : goals_(std::move(goals)), bank_(config), autonomy_(goals_.size()) {
    models::validate_goals(goals_, "goals");
    config.validate(goals_.size());
    state_ = bank_.make_state(goals_.size());
  }

  py::array_t<double> step(double t, const Rows& ee, const std::optional<Rows>& u_h,
                           const std::string& mode) {
    if (ee.size() != 3 && ee.size() != 7) {
      throw InputError(kPython, "ee_position: expected 3 values (x, y, z) or 7 (with qw..qz)");
    }
    if (u_h && u_h->size() != 3 && u_h->size() != 6) {
      throw InputError(kPython, "u_h: expected 3 values (vx, vy, vz) or 6 (with wx, wy, wz)");
    }
    require_finite(ee.data(), ee.size(), "ee_position");
    if (u_h) require_finite(u_h->data(), u_h->size(), "u_h");
    step_values(t, ee.data(), ee.size(), u_h ? u_h->data() : nullptr, u_h ? u_h->size() : 0,
                mode_from(mode));
    return beliefs();
  }

  /// One step from raw values: `ee` has 3 or 7 entries, `u_h` 3 or 6 (nullptr: no command).
  void step_values(double t, const double* ee, py::ssize_t n_ee, const double* u_h, py::ssize_t n_u,
                   models::ControlMode mode) {
    if (!std::isfinite(t) || t <= last_t_) {
      throw InputError(kPython, "t: expected a finite time after the previous step's");
    }
    models::InferenceInput in;
    in.time_s = t;
    in.end_effector = pose_from(ee, n_ee);
    in.user_twist = u_h != nullptr ? twist_from(u_h, n_u) : Twist::Zero();
    in.user_twist_valid = u_h != nullptr;
    in.mode = mode;
    models::PotentialFieldConfig field;
    field.rotation = n_ee == 7;
    models::potential_field_twists(in.end_effector, goals_, {}, field, autonomy_);
    in.autonomy_twists = autonomy_;
    in.goals = goals_;
    bank_.step(in, &state_);
    last_t_ = t;
  }

  [[nodiscard]] const models::BankState& state() const { return state_; }

  /// The current beliefs: one row per estimator (`estimators` order), one column per goal.
  py::array_t<double> beliefs() const {
    py::array_t<double> out({models::kEstimatorCount, goals_.size()});
    auto o = out.mutable_unchecked<2>();
    for (std::size_t k = 0; k < models::kEstimatorCount; ++k) {
      const auto p = state_.belief(models::kAllEstimators[k]).probabilities();
      for (std::size_t g = 0; g < goals_.size(); ++g) o(k, g) = p[g];
    }
    return out;
  }

  std::vector<std::size_t> map() const {
    std::vector<std::size_t> m;
    for (const auto k : models::kAllEstimators) m.push_back(state_.map(k));
    return m;
  }

  std::vector<double> confidence() const {
    std::vector<double> c;
    for (const auto k : models::kAllEstimators) c.push_back(state_.confidence(k));
    return c;
  }

  void reset() {
    bank_.reset(goals_.size(), &state_);
    last_t_ = -std::numeric_limits<double>::infinity();
  }

  const std::vector<models::Goal>& goals() const { return goals_; }

 private:
  std::vector<models::Goal> goals_;
  models::EstimatorBank bank_;
  models::BankState state_;
  std::vector<Twist> autonomy_;
  double last_t_ = -std::numeric_limits<double>::infinity();
};

void check_rows(const Rows& a, py::ssize_t rows, std::initializer_list<py::ssize_t> widths,
                const char* name) {
  const bool width_ok =
      a.ndim() == 2 && std::find(widths.begin(), widths.end(), a.shape(1)) != widths.end();
  if (!width_ok || a.shape(0) != rows) {
    throw InputError(kPython, std::string(name) + ": expected one row per time, of width " +
                                  std::to_string(*widths.begin()) + " or " +
                                  std::to_string(*(widths.end() - 1)));
  }
  require_finite(a.data(), a.size(), name);
}

/// Every row of a log through a fresh bank: probabilities (rows × estimators × goals), MAP goal
/// indices and confidences (rows × estimators), and rbii-2-adaptive's posterior mean of β (rows).
py::dict infer(std::vector<models::Goal> goals, const py::object& config, const Rows& t,
               const Rows& ee, const Rows& u_h,
               const std::optional<std::vector<std::string>>& modes) {
  const py::ssize_t rows = t.size();
  check_rows(ee, rows, {3, 7}, "ee");
  check_rows(u_h, rows, {3, 6}, "u_h");
  if (modes && static_cast<py::ssize_t>(modes->size()) != rows) {
    throw InputError(kPython, "modes: expected one mode per time");
  }
  std::vector<models::ControlMode> mode(rows, models::ControlMode::kFull);
  for (py::ssize_t i = 0; modes && i < rows; ++i) mode[i] = mode_from((*modes)[i]);
  PyEstimatorBank bank(std::move(goals), config_from(config));
  const std::size_t n = bank.goals().size();
  py::array_t<double> probs({static_cast<std::size_t>(rows), models::kEstimatorCount, n});
  py::array_t<std::int64_t> maps({static_cast<std::size_t>(rows), models::kEstimatorCount});
  py::array_t<double> conf({static_cast<std::size_t>(rows), models::kEstimatorCount});
  auto p = probs.mutable_unchecked<3>();
  auto m = maps.mutable_unchecked<2>();
  auto c = conf.mutable_unchecked<2>();
  py::array_t<double> beta_mean(static_cast<std::size_t>(rows));
  auto bm = beta_mean.mutable_unchecked<1>();
  const py::ssize_t w_ee = ee.shape(1);
  const py::ssize_t w_u = u_h.shape(1);
  for (py::ssize_t i = 0; i < rows; ++i) {
    bank.step_values(t.data()[i], ee.data() + i * w_ee, w_ee, u_h.data() + i * w_u, w_u, mode[i]);
    for (std::size_t k = 0; k < models::kEstimatorCount; ++k) {
      const auto kind = models::kAllEstimators[k];
      const auto b = bank.state().belief(kind).probabilities();
      for (std::size_t g = 0; g < n; ++g) p(i, k, g) = b[g];
      m(i, k) = static_cast<std::int64_t>(bank.state().map(kind));
      c(i, k) = bank.state().confidence(kind);
    }
    bm(i) = bank.state()[models::EstimatorKind::kRbii2Adaptive].beta_mean;
  }
  py::dict out;
  out["probabilities"] = probs;
  out["map"] = maps;
  out["confidence"] = conf;
  out["beta_mean"] = beta_mean;
  return out;
}

std::vector<std::string> estimator_names() {
  std::vector<std::string> names;
  for (const auto k : models::kAllEstimators) names.emplace_back(models::estimator_name(k));
  return names;
}

}  // namespace

void bind_inference(py::module_& m) {
  py::class_<models::Goal>(m, "Goal", "A named goal pose in the base frame (m, unit quaternion).")
      .def(py::init([](std::string name, const Vec3& position, const Eigen::Vector4d& q) {
             return models::Goal{std::move(name),
                                 Pose{position, Quat(q[0], q[1], q[2], q[3]).normalized()}};
           }),
           py::arg("name"), py::arg("position"),
           py::arg("orientation") = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0))
      .def_readonly("name", &models::Goal::name)
      .def_property_readonly("position", [](const models::Goal& g) { return g.pose.position; })
      .def_property_readonly("orientation",
                             [](const models::Goal& g) {
                               const Quat& q = g.pose.orientation;
                               return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
                             })
      .def("__repr__", [](const models::Goal& g) { return "Goal('" + g.name + "')"; });

  auto config = py::class_<models::InferenceConfig>(
      m, "InferenceConfig", "Every parameter of intent inference, with the defaults of the model.");
  config.def(py::init([](const py::kwargs& kw) { return config_with({}, kw); }))
      .def("with_values", &config_with, py::arg("values"),
           "A copy with the entries of `values` (a dict of inference keys) set.")
      .def("validate", &models::InferenceConfig::validate, py::arg("n_goals"))
      .def_property(
          "subspace",
          [](const models::InferenceConfig& c) {
            return std::string(models::action_subspace_name(c.subspace));
          },
          [](models::InferenceConfig& c, const std::string& s) {
            c = config_with(c, py::dict(py::arg("subspace") = s));
          })
      .def_readwrite("prior", &models::InferenceConfig::prior)
      .def_readwrite("switch_rate_hz", &models::InferenceConfig::switch_rate_hz)
      .def(py::self == py::self);
  for (const auto& p : models::inference_parameters()) {
    const auto member = p.member;
    config.def_property(
        std::string(p.key).c_str(),
        [member](const models::InferenceConfig& c) { return c.*member; },
        [member](models::InferenceConfig& c, double v) { c.*member = v; });
  }

  py::class_<PyEstimatorBank>(m, "EstimatorBank",
                              "The five estimators side by side on one shared input per step.")
      .def(py::init([](std::vector<models::Goal> goals, const py::object& config) {
             return PyEstimatorBank(std::move(goals), config_from(config));
           }),
           py::arg("goals"), py::arg("config") = py::none())
      .def("step", &PyEstimatorBank::step, py::arg("t"), py::arg("ee_position"),
           py::arg("u_h") = py::none(), py::arg("mode") = "full",
           "One inference step; returns the beliefs (estimators x goals).")
      .def("beliefs", &PyEstimatorBank::beliefs)
      .def("map", &PyEstimatorBank::map)
      .def("confidence", &PyEstimatorBank::confidence)
      .def("reset", &PyEstimatorBank::reset)
      .def_property_readonly("goals", &PyEstimatorBank::goals);
  m.attr("ESTIMATORS") = estimator_names();
  std::vector<std::string> keys;
  for (const auto& p : models::inference_parameters()) keys.emplace_back(p.key);
  m.attr("INFERENCE_PARAMETERS") = keys;
  m.def("infer", &infer, py::arg("goals"), py::arg("config"), py::arg("t"), py::arg("ee"),
        py::arg("u_h"), py::arg("modes") = py::none(),
        "Batch inference over a whole log: one step per row of t (N), ee (N x 3|7), u_h "
        "(N x 3|6) and modes (N names, or None for 'full').");
}

}  // namespace telos::python
