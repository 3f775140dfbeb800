// The live status of a HIL run: its text, and how often each style prints it.
#include "telos/hardware/hil_status_line.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

namespace telos::hardware {
namespace {

HilStatus example() {
  HilStatus s;
  s.t_s = 12.3;
  s.mode = "translation";
  s.estimator = "rbii-2";
  s.map_goal = "cup_left";
  s.confidence = 0.8249;
  s.alpha = 0.55;
  s.fresh = true;
  s.states_lost = 2;
  s.ticks_without_state = 3;
  return s;
}

std::string format(const HilStatus& s) {
  std::array<char, 256> buffer{};
  const std::size_t n = HilStatusLine::format(s, buffer);
  return std::string(buffer.data(), n);
}

/// Everything `style` writes for ticks 0 … ticks-1 at dt = 0.01 s, then `finish`.
std::string printed(StatusStyle style, int ticks) {
  std::FILE* f = std::tmpfile();
  EXPECT_NE(f, nullptr);
  HilStatusLine line(style, f, 0.01);
  for (int tick = 0; tick < ticks; ++tick) {
    HilStatus s = example();
    s.t_s = tick * 0.01;
    line.update(tick, s);
  }
  line.finish();
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  std::fclose(f);
  return text;
}

std::size_t count(const std::string& text, char c) {
  std::size_t n = 0;
  for (const char x : text) n += x == c ? 1 : 0;
  return n;
}

TEST(HilStatusLine, NamesTimeModeGoalConfidenceAlphaAndTheLink) {
  EXPECT_EQ(format(example()),
            "t 12.30 s  mode translation  rbii-2 cup_left C 0.82  alpha 0.55  link ok (lost 2, 3 "
            "ticks without state)");
  HilStatus waiting = example();
  waiting.fresh = false;
  EXPECT_NE(format(waiting).find("link waiting (lost 2,"), std::string::npos);
}

TEST(HilStatusLine, TruncatesToItsBufferWithoutOverrunning) {
  std::array<char, 16> small{};
  EXPECT_EQ(HilStatusLine::format(example(), small), 15u);
  EXPECT_EQ(std::string(small.data()), "t 12.30 s  mode");
}

TEST(HilStatusLine, LinesStylePrintsOneWholeLinePerSecondOfTheTrial) {
  const std::string text = printed(StatusStyle::kLines, 250);  // ticks 0, 100, 200
  EXPECT_EQ(count(text, '\n'), 3u);
  EXPECT_EQ(count(text, '\r'), 0u);
  EXPECT_EQ(text.rfind("t 0.00 s", 0), 0u);
  EXPECT_NE(text.find("\nt 1.00 s"), std::string::npos);
  EXPECT_NE(text.find("\nt 2.00 s"), std::string::npos);
}

TEST(HilStatusLine, LiveStyleRewritesOneLineTenTimesPerSecond) {
  const std::string text = printed(StatusStyle::kLive, 100);  // ticks 0, 10, …, 90
  EXPECT_EQ(count(text, '\r'), 10u);
  EXPECT_EQ(count(text, '\n'), 1u) << "only finish() ends the line";
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\rt 0.90 s"), std::string::npos);
}

TEST(HilStatusLine, NoneStylePrintsNothing) { EXPECT_EQ(printed(StatusStyle::kNone, 300), ""); }

TEST(HilStatusLine, AutomaticStyleIsLinesWithoutATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(automatic_status_style(f), StatusStyle::kLines);
  std::fclose(f);
}

}  // namespace
}  // namespace telos::hardware
