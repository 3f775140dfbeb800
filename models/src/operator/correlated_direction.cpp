#include "telos/models/operator/correlated_direction.hpp"

#include <cmath>

namespace telos::models {

namespace {

Vec3 rotate(const Vec3& v, const Vec3& rotation) {
  const double angle = rotation.norm();
  if (angle <= 0.0) return v;
  return Eigen::AngleAxisd(angle, rotation / angle) * v;
}

}  // namespace

CorrelatedDirection::CorrelatedDirection(const OperatorParams& params, double dt_s)
    : decay_(std::exp(-dt_s / params.correlation_time_s)),
      drive_(params.direction_error_sd_rad * std::sqrt(1.0 - decay_ * decay_)),
      sd_(params.direction_error_sd_rad),
      bias_(params.direction_bias_rad) {}

void CorrelatedDirection::start(Vec3* error, RandomStream& rng) const {
  for (int i = 0; i < 3; ++i) (*error)[i] = sd_ * rng.normal();
}

void CorrelatedDirection::advance(Vec3* error, RandomStream& rng) const {
  for (int i = 0; i < 3; ++i) (*error)[i] = decay_ * (*error)[i] + drive_ * rng.normal();
}

SmallVec CorrelatedDirection::apply(const SmallVec& mean, const Vec3& error) const {
  SmallVec out = mean;
  if (mean.size() == 1) {
    out[0] = mean[0] * std::cos(error.x() + bias_);
    return out;
  }
  const Vec3 rotation = error + Vec3(0.0, 0.0, bias_);
  for (Eigen::Index block = 0; block + 3 <= mean.size(); block += 3) {
    out.segment<3>(block) = rotate(mean.segment<3>(block), rotation);
  }
  return out;
}

}  // namespace telos::models
