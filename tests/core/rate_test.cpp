#include "telos/core/rate.hpp"

#include <gtest/gtest.h>

#include <tuple>

#include "telos/core/input_error.hpp"

namespace telos {
namespace {

TEST(Rate, RejectsBadPeriodsAndOffsets) {
  EXPECT_THROW(std::ignore = Rate::every(0), InputError);
  EXPECT_THROW(std::ignore = Rate::every(3, 3), InputError);
  EXPECT_THROW(std::ignore = Rate::every(3, -1), InputError);
  EXPECT_TRUE(Rate::every(10, 9).fires(19));
  EXPECT_FALSE(Rate::every(10, 9).fires(20));
}

TEST(Rate, DefaultFiresEveryTick) {
  const Rate r;
  for (int t = 0; t < 5; ++t) EXPECT_TRUE(r.fires(t));
}

}  // namespace
}  // namespace telos
