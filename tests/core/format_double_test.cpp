#include "telos/core/format_double.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace telos {
namespace {

double read_back(const std::string& text) {
  double v = std::numeric_limits<double>::quiet_NaN();
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(r.ptr, text.data() + text.size()) << text;
  return v;
}

TEST(FormatDouble, ShortestRoundTripAndNamedSpecials) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_double(-0.0), "0");
  EXPECT_EQ(format_double(1e-20), "1e-20");
  EXPECT_EQ(format_double(1e-06), "1e-06");
  EXPECT_EQ(format_double(2.5e300), "2.5e+300");
  EXPECT_EQ(format_double(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_double(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_double(-std::numeric_limits<double>::infinity()), "-inf");
  const double x = 0.1 + 0.2;
  EXPECT_EQ(format_double(x), "0.30000000000000004");
}

TEST(FormatDouble, AppendsWithoutTouchingWhatIsThere) {
  std::string out = "t=";
  append_double(out, 0.25);
  out += ',';
  append_double(out, -3.0);
  EXPECT_EQ(out, "t=0.25,-3");
}

// Any finite double reads back to the same bits (-0 reads back as +0, which compares equal).
RC_GTEST_PROP(FormatDouble, ReadsBackExactly, (std::uint64_t bits)) {
  const double x = std::bit_cast<double>(bits);
  RC_PRE(std::isfinite(x));
  const std::string text = format_double(x);
  RC_ASSERT(read_back(text) == x);
  if (x != 0.0) RC_ASSERT(std::bit_cast<std::uint64_t>(read_back(text)) == bits);
  RC_ASSERT(text.find_first_of(" ,\n") == std::string::npos);
}

}  // namespace
}  // namespace telos
