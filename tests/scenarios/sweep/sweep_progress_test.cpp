#include "telos/scenarios/sweep_progress.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {
namespace {

TEST(SweepProgress, Durations) {
  EXPECT_EQ(format_duration(0.0), "0s");
  EXPECT_EQ(format_duration(11.2), "12s");  // rounded up
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(7260.0), "2h01m");
  EXPECT_EQ(format_duration(-1.0), "--");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "--");
}

TEST(SweepProgress, BarShowsDoneRateAndEta) {
  // 540 of 12100 at 35.2/s: 11560 / 35.2 = 328.4 s -> 5m29s; 540/12100 = 4.46 %; 30 * 0.0446
  // = 1.3 -> one '#'.
  EXPECT_EQ(format_progress_bar(540, 12100, 35.2),
            "[#.............................]  540/12100 trials (4.5%)  35.2 trials/s  ETA 5m29s");
  EXPECT_EQ(format_progress_bar(10, 10, 4.0, 4),
            "[####]  10/10 trials (100.0%)  4.0 trials/s  ETA 0s");
  EXPECT_EQ(format_progress_bar(0, 10, 0.0, 4), "[....]  0/10 trials (0.0%)  0.0 trials/s  ETA --");
}

TEST(SweepProgress, ParsedStylesAndAClearErrorForOthers) {
  EXPECT_EQ(parse_progress_style("auto"), ProgressStyle::kAutomatic);
  EXPECT_EQ(parse_progress_style("bar"), ProgressStyle::kBar);
  EXPECT_EQ(parse_progress_style("lines"), ProgressStyle::kLines);
  EXPECT_EQ(parse_progress_style("none"), ProgressStyle::kNone);
  try {
    (void)parse_progress_style("dots");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--progress"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected auto, bar, lines or none, got 'dots'"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepProgress, AutomaticIsLinesWhenNotATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(SweepProgress(file, ProgressStyle::kAutomatic, 10, 0).style(), ProgressStyle::kLines);
  EXPECT_EQ(SweepProgress(nullptr, ProgressStyle::kBar, 10, 0).style(), ProgressStyle::kNone);
  std::fclose(file);
}

}  // namespace
}  // namespace telos::scenarios
