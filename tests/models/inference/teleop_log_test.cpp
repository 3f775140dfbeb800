// The teleoperation log reader's column maps: a log written under other names, in another
// order, with columns of its own, reads back to the same rows through `--columns`; a trace is
// recognised by its header and thinned to the inference ticks.
#include "telos/models/inference/teleop_log.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "telos/core/trace_sink.hpp"

namespace {

namespace fs = std::filesystem;
using telos::models::ColumnMapping;
using telos::models::Goal;
using telos::models::LogReadOptions;
using telos::models::read_teleop_log;
using telos::models::TeleopLog;

std::vector<Goal> two_goals() {
  std::vector<Goal> goals(2);
  goals[0].name = "A";
  goals[0].pose.position = telos::Vec3(0.4, 0.2, 0.0);
  goals[1].name = "B";
  goals[1].pose.position = telos::Vec3(0.4, -0.3, 0.0);
  return goals;
}

/// Writes `text` to a file of this process's own and reads it as a log.
TeleopLog read_text(const std::string& name, const std::string& text,
                    const LogReadOptions& options = {}) {
  const fs::path p =
      fs::temp_directory_path() / ("telos_teleop_log_" + std::to_string(::getpid()) + name);
  std::ofstream(p, std::ios::binary) << text;
  TeleopLog log = read_teleop_log(p, two_goals(), options);
  fs::remove(p);
  return log;
}

void expect_same_rows(const TeleopLog& a, const TeleopLog& b) {
  RC_ASSERT(a.rows.size() == b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    RC_ASSERT(a.rows[i].t == b.rows[i].t);
    RC_ASSERT(a.rows[i].pose.position == b.rows[i].pose.position);
    RC_ASSERT(a.rows[i].user_twist == b.rows[i].user_twist);
    RC_ASSERT(a.rows[i].mode == b.rows[i].mode);
    RC_ASSERT(a.rows[i].goal == b.rows[i].goal);
  }
}

RC_GTEST_PROP(TeleopLogColumns, RenamedReorderedColumnsReadTheSameRows, ()) {
  const std::vector<std::string> names = {"t", "x", "y", "z", "vx", "vy", "vz", "mode", "goal"};
  const auto rows = *rc::gen::inRange<std::size_t>(1, 8);
  // Each row's values: time increases; the rest are any finite numbers.
  std::vector<std::vector<std::string>> values;
  double t = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    t += *rc::gen::inRange(1, 1000) * 1e-3;
    std::vector<std::string> v = {telos::format_double(t)};
    for (int c = 0; c < 6; ++c) {
      v.push_back(telos::format_double(*rc::gen::inRange(-1000, 1000) * 1e-3));
    }
    v.push_back(*rc::gen::element<std::string>("translation", "wrist", "full"));
    v.push_back(*rc::gen::element<std::string>("A", "B"));
    values.push_back(v);
  }
  const auto csv = [&](const std::vector<std::string>& header, const std::vector<std::size_t>& at,
                       std::size_t extra) {
    std::string text;
    for (std::size_t i = 0; i < header.size(); ++i) text += (i ? "," : "") + header[i];
    for (std::size_t e = 0; e < extra; ++e) text += ",extra" + std::to_string(e);
    text += '\n';
    for (const auto& v : values) {
      for (std::size_t i = 0; i < at.size(); ++i) text += (i ? "," : "") + v[at[i]];
      for (std::size_t e = 0; e < extra; ++e) text += ",note";
      text += '\n';
    }
    return text;
  };
  std::vector<std::size_t> identity(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) identity[i] = i;
  std::vector<std::size_t> shuffled = identity;
  std::rotate(shuffled.begin(), shuffled.begin() + *rc::gen::inRange<std::size_t>(0, 9),
              shuffled.end());
  if (*rc::gen::arbitrary<bool>()) std::reverse(shuffled.begin(), shuffled.end());
  std::vector<std::string> header;
  std::vector<ColumnMapping> map;
  for (const std::size_t c : shuffled) {
    const bool rename = *rc::gen::arbitrary<bool>();
    header.push_back(rename ? "my_" + names[c] : names[c]);
    if (rename) map.push_back({names[c], "my_" + names[c]});
  }
  // Columns of the file's own are ignored only with a map.
  const std::size_t extra = map.empty() ? 0 : *rc::gen::inRange<std::size_t>(0, 3);
  const TeleopLog plain = read_text("plain.csv", csv(names, identity, 0));
  LogReadOptions options;
  options.columns = map;
  const TeleopLog mapped = read_text("mapped.csv", csv(header, shuffled, extra), options);
  expect_same_rows(plain, mapped);
}

TEST(TeleopLogTrace, RecognisedByItsHeaderAndThinnedToTheInferenceTicks) {
  EXPECT_TRUE(telos::models::is_trace_header("t,q1,q2,ee_x,ee_y,uh_vx"));
  EXPECT_FALSE(telos::models::is_trace_header("t,x,y,z,vx,vy,vz"));
  EXPECT_FALSE(telos::models::is_trace_header("t,ee_x,uh_vx"));  // no joints: not a trace
  std::string trace = "t,q1,ee_x,ee_y,ee_z,uh_vx,uh_vy,uh_vz,mode,true_goal,alpha\n";
  for (int i = 0; i < 12; ++i) {
    trace += telos::format_double(i * 0.02) + ",1," + std::to_string(i) +
             ",0,0,0.1,0,0,translation,A,0\n";
  }
  LogReadOptions options;
  options.trace_inference_rate_hz = 10.0;  // dt = 0.02 s: every 5th tick
  const TeleopLog log = read_text("trace.csv", trace, options);
  EXPECT_EQ(log.format, telos::models::LogFormat::kTrace);
  EXPECT_EQ(log.inference_period, 5u);
  ASSERT_EQ(log.rows.size(), 3u);  // ticks 0, 5, 10
  EXPECT_EQ(log.rows[1].pose.position.x(), 5.0);
  EXPECT_EQ(log.rows[2].line, 12);  // tick 10 is on line 12
  EXPECT_DOUBLE_EQ(log.rows[2].t, 0.2);
  EXPECT_TRUE(log.has_goal);
  EXPECT_FALSE(log.has_orientation);
}

}  // namespace
