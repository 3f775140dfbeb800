// A resolved-rate step (FK, Jacobian, DLS, limits, integration) allocates no heap memory: this
// binary counts every global operator new.
#include <gtest/gtest.h>

#include "support/counting_new.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"

namespace telos::models {
namespace {

TEST(ResolvedRateAllocation, AStepAllocatesNothing) {
  const ResolvedRateController c;
  ArmState s;
  s.q << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233;
  ArmCommand cmd;
  cmd.twist << 0.05, 0.02, -0.01, 0.1, 0.0, 0.05;
  cmd.gripper_rate = 0.3;
  const long before = telos::test::allocation_count();
  for (int i = 0; i < 1000; ++i) s = c.step(s, cmd, 0.01, i);
  const long after = telos::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(s.gripper, 0.5);  // the loop really ran
}

}  // namespace
}  // namespace telos::models
