#pragma once

#include "telos/hardware/arm_driver.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"

namespace telos::hardware {

/// The project's MICO model (telos::models) as a driver's arm: resolved-rate control for
/// Cartesian commands, the model's joint limits, continuous joints wrapped into [0, 2π) and
/// bounded joints stopped at their limits, exactly as `telos run` integrates the arm.
class MicoPlant final : public ArmPlant {
 public:
  explicit MicoPlant(models::ResolvedRateOptions options = {}) : controller_(options) {}

  [[nodiscard]] std::optional<JointArray> resolve_twist(const JointArray& q,
                                                        const JointArray& twist,
                                                        double dt_s) const override;
  [[nodiscard]] PlantStep step(const JointArray& q, double gripper, const JointArray& qd,
                               double gripper_rate, double dt_s) const override;
  [[nodiscard]] const models::ResolvedRateController& controller() const { return controller_; }

 private:
  models::ResolvedRateController controller_;
};

}  // namespace telos::hardware
