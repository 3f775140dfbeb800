// MICO kinematics (FK, Jacobian) and the arm's collision check in a scene.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/world/collision_world.hpp"

namespace py = pybind11;

namespace telos::python {

namespace {

const models::MicoKinematics& kinematics() {
  static const models::MicoKinematics k;
  return k;
}

models::CollisionRequest request(bool scene, bool self) {
  models::CollisionRequest r;
  r.scene = scene;
  r.self = self;
  return r;
}

py::dict collision_dict(const models::CollisionResult& r) {
  py::dict d;
  d["in_collision"] = r.in_collision;
  d["a"] = r.in_collision ? py::object(py::str(std::string(r.pair.name_a))) : py::none();
  d["b"] = r.in_collision ? py::object(py::str(std::string(r.pair.name_b))) : py::none();
  return d;
}

py::dict distance_dict(const models::DistanceResult& r) {
  py::dict d;
  d["distance"] = r.distance;
  d["in_collision"] = r.in_collision;
  d["a"] = std::string(r.pair.name_a);
  d["b"] = std::string(r.pair.name_b);
  d["point_a"] = r.point_a;
  d["point_b"] = r.point_b;
  return d;
}

void require_finite(const Joints& q) {
  if (!q.allFinite()) throw py::value_error("q: expected six finite joint angles (rad)");
}

}  // namespace

void bind_robot(py::module_& m) {
  m.def(
      "forward_kinematics",
      [](const Joints& q) {
        require_finite(q);
        return Eigen::Matrix4d(kinematics().end_effector(q).matrix());
      },
      py::arg("q"), "The end-effector frame at joint angles q (rad) as a 4x4 matrix (m).");
  m.def(
      "link_frames",
      [](const Joints& q) {
        require_finite(q);
        const auto frames = kinematics().link_frames(q);
        py::array_t<double> out({std::size_t{7}, std::size_t{4}, std::size_t{4}});
        auto o = out.mutable_unchecked<3>();
        for (py::ssize_t f = 0; f < 7; ++f) {
          for (py::ssize_t i = 0; i < 4; ++i) {
            for (py::ssize_t j = 0; j < 4; ++j) o(f, i, j) = frames[f].matrix()(i, j);
          }
        }
        return out;
      },
      py::arg("q"), "Every DH frame at q (rad): 7 x 4 x 4, base first, end effector last.");
  m.def(
      "jacobian",
      [](const Joints& q) {
        require_finite(q);
        return models::Jacobian(kinematics().jacobian(q));
      },
      py::arg("q"), "The 6x6 geometric Jacobian at q (rad): rows [v; w], per joint rate.");

  py::class_<models::CollisionWorld>(m, "CollisionWorld",
                                     "The MICO in a scenario's scene, for collision queries.")
      .def(
          "collide",
          [](models::CollisionWorld& w, const Joints& q, double gripper, bool scene, bool self) {
            require_finite(q);
            return collision_dict(w.collide({q, gripper}, request(scene, self)));
          },
          py::arg("q"), py::arg("gripper") = 0.0, py::arg("scene") = true,
          py::arg("self_collision") = true,
          "Whether the arm at q (rad) with the gripper closure collides: in_collision and the "
          "first colliding pair's bodies a and b.")
      .def(
          "distance",
          [](models::CollisionWorld& w, const Joints& q, double gripper, bool scene, bool self) {
            require_finite(q);
            return distance_dict(w.distance({q, gripper}, request(scene, self)));
          },
          py::arg("q"), py::arg("gripper") = 0.0, py::arg("scene") = true,
          py::arg("self_collision") = true,
          "The smallest distance (m) over the pairs, the closest pair and its nearest points.");
}

}  // namespace telos::python
