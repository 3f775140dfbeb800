#pragma once
/// @file Bitwise equality of values, for caches keyed on the exact inputs of a computation: two
/// values with the same bits give any deterministic function the same result bits, while `==`
/// calls −0 and +0 equal (their sines, products and printed text differ in sign) and NaN unequal
/// to itself.

#include <cstring>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"

namespace telos {

/// Whether `a` and `b` (vectors or matrices of one fixed-size type) hold the same bits.
template <class Derived>
[[nodiscard]] bool same_bits(const Eigen::PlainObjectBase<Derived>& a,
                             const Eigen::PlainObjectBase<Derived>& b) {
  static_assert(Derived::SizeAtCompileTime != Eigen::Dynamic, "a fixed-size type");
  return std::memcmp(a.data(), b.data(), sizeof(typename Derived::Scalar) * a.size()) == 0;
}

/// Whether two doubles hold the same bits.
[[nodiscard]] inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Whether two poses hold the same bits: position and quaternion coefficients.
[[nodiscard]] inline bool same_bits(const Pose& a, const Pose& b) {
  return same_bits(a.position, b.position) &&
         same_bits(a.orientation.coeffs(), b.orientation.coeffs());
}

}  // namespace telos
