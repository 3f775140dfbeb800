#include "telos/models/assist/blending.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace telos::models {
namespace {

TEST(BlendAlpha, SpecDefaults) {
  const InferenceConfig c;  // δ1 = 0.3, δ2 = 0.9, δ3 = 0.7
  EXPECT_EQ(blend_alpha(0.0, c), 0.0);
  EXPECT_EQ(blend_alpha(0.3, c), 0.0);
  // Halfway between δ1 and δ2: 0.7 · 0.3/0.6 = 0.35.
  EXPECT_NEAR(blend_alpha(0.6, c), 0.35, 1e-15);
  EXPECT_EQ(blend_alpha(0.9, c), 0.7);
  EXPECT_EQ(blend_alpha(1.0, c), 0.7);
  // Eq. 12 as printed, δ3/(δ2 − δ1) · C, would give 1.05 just below δ2; ours never exceeds δ3.
  EXPECT_LE(blend_alpha(0.8999, c), 0.7);
}

TEST(Blend, IsTheLinearMix) {
  Twist u = Twist::Zero();
  u[0] = 1.0;
  Twist r = Twist::Zero();
  r[1] = 2.0;
  const Twist b = blend(u, r, 0.25);
  EXPECT_EQ(b[0], 0.75);
  EXPECT_EQ(b[1], 0.5);
  EXPECT_EQ(blend(u, r, 0.0), u);
}

RC_GTEST_PROP(BlendAlpha, InRangeContinuousAndNonDecreasing, ()) {
  const double d1 = *rc::gen::inRange(0, 990) / 1000.0;
  const double d2 = d1 + *rc::gen::inRange(1, static_cast<int>((1.0 - d1) * 1000) + 1) / 1000.0;
  const double d3 = *rc::gen::inRange(0, 1001) / 1000.0;
  RC_PRE(d2 <= 1.0);
  const double c1 = *rc::gen::inRange(0, 100001) / 100000.0;
  const double c2 = *rc::gen::inRange(0, 100001) / 100000.0;
  const double lo = std::min(c1, c2);
  const double hi = std::max(c1, c2);
  const double a_lo = blend_alpha(lo, d1, d2, d3);
  const double a_hi = blend_alpha(hi, d1, d2, d3);
  RC_ASSERT(a_lo >= 0.0 && a_hi <= d3);
  RC_ASSERT(a_lo <= a_hi);
  // Lipschitz with constant δ3/(δ2 − δ1): continuous, no jump at δ1 or δ2.
  RC_ASSERT(a_hi - a_lo <= d3 / (d2 - d1) * (hi - lo) + 1e-12);
}

}  // namespace
}  // namespace telos::models
