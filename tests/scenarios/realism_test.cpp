// The realism statistics and distances (docs/realism.md) on hand-made reaches, and a small
// realism run on synthetic logs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/source_tree.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/realism_report.hpp"

namespace telos::scenarios {
namespace {

TEST(RealismDistances, WassersteinAndKolmogorovSmirnovByHand) {
  // F_a − F_b is 1/2 on [1, 2): W1 = 0.5; the largest gap is 1/2.
  EXPECT_DOUBLE_EQ(wasserstein1({0.0, 1.0}, {0.0, 2.0}), 0.5);
  EXPECT_DOUBLE_EQ(ks_distance({0.0, 1.0}, {0.0, 2.0}), 0.5);
  // Disjoint samples: KS 1, W1 the difference of the means.
  EXPECT_DOUBLE_EQ(ks_distance({1.0, 2.0, 3.0}, {4.0, 5.0}), 1.0);
  EXPECT_DOUBLE_EQ(wasserstein1({1.0, 2.0, 3.0}, {4.0, 5.0}), 2.5);
  EXPECT_DOUBLE_EQ(ks_distance({3.0, 1.0, 2.0}, {1.0, 2.0, 3.0}), 0.0);
  // A statistic only one side shows is as far apart as can be.
  EXPECT_EQ(ks_distance({}, {1.0}), 1.0);
  EXPECT_TRUE(std::isinf(wasserstein1({1.0}, {})));
  EXPECT_EQ(wasserstein1({}, {}), 0.0);
}

TEST(RealismStatistics, AHandMadeReach) {
  // Six rows 0.1 s apart, 4 mm each along +x toward a goal 0.05 m ahead (never within the
  // 0.02 m where a reach ends); moving, moving, idle, idle, moving, idle.
  RealismTrajectory r;
  r.goal = Vec3(0.05, 0.0, 0.0);
  const double v = 0.04;
  const std::array<double, 6> cmd = {v, v, 0.0, 0.0, v, 0.0};
  for (int i = 0; i < 6; ++i) {
    r.t.push_back(0.1 * i);
    r.position.emplace_back(0.004 * i, 0.0, 0.0);
    r.command.emplace_back(cmd[static_cast<std::size_t>(i)], 0.0, 0.0);
  }
  RealismSamples s;
  add_realism_samples(r, &s);
  using S = RealismStatistic;
  EXPECT_EQ(s.of(S::kSpeed), (std::vector<double>{v, v, v}));
  EXPECT_EQ(s.of(S::kGoalAngle), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(s.of(S::kIdleFraction), (std::vector<double>{0.5}));
  ASSERT_EQ(s.of(S::kIdleBout).size(), 1u);  // the trailing idle row is not a bout
  EXPECT_NEAR(s.of(S::kIdleBout)[0], 0.2, 1e-12);
  EXPECT_NEAR(s.of(S::kPathRatio)[0], 0.02 / 0.05, 1e-12);
  EXPECT_NEAR(s.of(S::kTimePerDistance)[0], 0.5 / 0.05, 1e-12);
  EXPECT_EQ(s.of(S::kVelocityPeaks), (std::vector<double>{2.0}));
  // Progress 0, 0.08 and 0.32 of the way: bins 0, 0 and 3.
  EXPECT_EQ(s.angle_count[0], 2u);
  EXPECT_EQ(s.angle_count[3], 1u);
}

// `rows` rows 0.1 s apart, 1 cm each along +x from the origin toward a goal `goal_x` ahead,
// moving at 0.1 m/s at every row.
RealismTrajectory straight_reach(double goal_x, int rows) {
  RealismTrajectory r;
  r.goal = Vec3(goal_x, 0.0, 0.0);
  for (int i = 0; i < rows; ++i) {
    r.t.push_back(0.1 * i);
    r.position.emplace_back(0.01 * i, 0.0, 0.0);
    r.command.emplace_back(0.1, 0.0, 0.0);
  }
  return r;
}

TEST(RealismStatistics, AReachEndsAtItsFirstRowWithinTheEndRadiusOfTheGoal) {
  // Seven rows toward a goal 4.5 cm ahead: row 3 (1.5 cm from the goal) is the reach's last;
  // rows 4–6 (at the goal and past it) are not part of it, as a simulated trial that goes on to
  // grasp is cut where the recordings stop.
  RealismTrajectory r = straight_reach(0.045, 7);
  RealismSamples s;
  add_realism_samples(r, &s);
  using S = RealismStatistic;
  EXPECT_EQ(s.of(S::kSpeed).size(), 4u);  // rows 0–3
  ASSERT_EQ(s.of(S::kTimePerDistance).size(), 1u);
  EXPECT_NEAR(s.of(S::kTimePerDistance)[0], 0.3 / 0.045, 1e-12);
  EXPECT_NEAR(s.of(S::kPathRatio)[0], 0.03 / 0.045, 1e-12);
  EXPECT_EQ(s.reaches, 1u);
  EXPECT_EQ(s.arrived, 1u);
  // Row 1 already within the end radius: two rows, not a reach.
  r.position[1] = Vec3(0.04, 0.0, 0.0);
  RealismSamples short_reach;
  add_realism_samples(r, &short_reach);
  EXPECT_TRUE(short_reach.of(S::kSpeed).empty());
}

TEST(RealismStatistics, AReachArrivesWhenARowIsWithinTheArrivalRadius) {
  // Five rows toward a goal 5.8 cm ahead: the last row (4 cm) is 1.8 cm from the goal, inside
  // kArrivalRadius (2.5 cm); with the goal 1 cm further (2.8 cm away) it does not arrive, and
  // still adds its statistics.
  RealismTrajectory r = straight_reach(0.058, 5);
  RealismSamples s;
  add_realism_samples(r, &s);
  r.goal.x() += 0.01;
  add_realism_samples(r, &s);
  EXPECT_EQ(s.reaches, 2u);
  EXPECT_EQ(s.arrived, 1u);
  EXPECT_EQ(s.of(RealismStatistic::kTimePerDistance).size(), 2u);
}

TEST(RealismStatistics, AReachWithoutCommandsAddsNothing) {
  RealismTrajectory r;
  for (int i = 0; i < 5; ++i) {
    r.t.push_back(i);
    r.position.emplace_back(0.0, 0.0, 0.0);
    r.command.emplace_back(0.0, 0.0, 0.0);
  }
  RealismSamples s;
  add_realism_samples(r, &s);
  for (const auto& v : s.values) EXPECT_TRUE(v.empty());
}

TEST(RealismReport, ParticipantsAreFoldersWithoutTheirRoundSuffix) {
  EXPECT_EQ(participant_of("data/P20260223_193332_r07/log.csv"), "P20260223_193332");
  EXPECT_EQ(participant_of("data/alice/log.csv"), "alice");
  EXPECT_EQ(participant_of("data/bob_rx/log.csv"), "bob_rx");
}

// Synthetic logs: participant p drives straight at the goal at speed 0.02 (p + 1) m/s,
// idle every third row.
std::filesystem::path write_synthetic(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "goals.yaml") << "goals:\n  - name: g0\n    position: [0.65, 0.0, 0.35]\n"
                                       "  - name: g1\n    position: [0.70, -0.05, 0.35]\n";
  for (int p = 0; p < 2; ++p) {
    for (int round = 1; round <= 2; ++round) {
      const auto folder = dir / ("P" + std::to_string(p) + "_r0" + std::to_string(round));
      std::filesystem::create_directories(folder);
      std::ofstream log(folder / "log.csv");
      log << "t,x,y,z,vx,vy,vz,goal\n";
      Vec3 x(0.30, -0.025, 0.50);
      const Vec3 goal(0.65, 0.0, 0.35);
      for (int i = 0; i < 120; ++i) {
        const Vec3 dir_to = (goal - x).normalized();
        const Vec3 v = i % 3 == 2 ? Vec3::Zero() : Vec3(0.02 * (p + 1) * dir_to);
        log << 0.055 * i << "," << x.x() << "," << x.y() << "," << x.z() << "," << v.x() << ","
            << v.y() << "," << v.z() << ",g0\n";
        x += v * 0.055;
      }
    }
  }
  return dir / "goals.yaml";
}

TEST(RealismReport, ComparesSyntheticLogsWithSimulatedTrials) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "realism";
  RealismRequest request;
  request.goals_file = write_synthetic(dir);
  for (const char* f : {"P0_r01", "P0_r02", "P1_r01", "P1_r02"}) {
    request.logs.push_back(dir / f / "log.csv");
  }
  request.scenario = telos::test::source_dir() / "scenarios/realism/cr5-layout.yaml";
  request.overrides = {parse_override("trial.time_limit_s=6")};
  request.trials = 3;
  const RealismReport report = run_realism(request);
  ASSERT_EQ(report.participants.size(), 2u);
  ASSERT_EQ(report.distances.size(), kRealismStatisticCount);
  const auto& speed = report.distances[static_cast<std::size_t>(RealismStatistic::kSpeed)];
  // The two participants' speeds never overlap: leaving either out, KS is 1.
  EXPECT_DOUBLE_EQ(speed.lopo_ks_max, 1.0);
  EXPECT_DOUBLE_EQ(speed.lopo_ks_mean, 1.0);
  EXPECT_EQ(speed.recorded_n, 4u * 80u);
  EXPECT_GT(speed.simulated_n, 0u);
  for (const auto& d : report.distances) {
    EXPECT_TRUE(std::isfinite(d.ks) && d.ks >= 0.0 && d.ks <= 1.0);
    EXPECT_TRUE(std::isfinite(d.w1) && d.w1 >= 0.0);
  }
  // The idle fraction of every recorded reach is 40 / 120.
  for (const auto& [who, s] : report.participants) {
    for (const double f : s.of(RealismStatistic::kIdleFraction)) EXPECT_NEAR(f, 1.0 / 3.0, 1e-12);
  }
  const std::string csv = realism_distances_csv(report);
  EXPECT_THAT(csv, ::testing::StartsWith("statistic,ks,w1,"));
  // Each synthetic reach covers 80 × 0.055 s at 0.02 or 0.04 m/s (8.8 or 17.6 cm) of the
  // 38.3 cm to its goal: none arrives; 3 simulated trials of 6 s at most 0.05 m/s do not either.
  EXPECT_EQ(report.recorded.reaches, 4u);
  EXPECT_EQ(report.recorded.arrived, 0u);
  EXPECT_EQ(report.simulated.reaches, 3u);
  EXPECT_EQ(report.simulated.arrived, 0u);
  EXPECT_EQ(realism_arrivals_csv(report),
            "source,participant,reaches,arrived,share\nrecorded,all,4,0,0\nrecorded,P0,2,0,0\n"
            "recorded,P1,2,0,0\nsimulated,simulated,3,0,0\n");
  // One participant is not enough to measure the spread between people.
  request.logs.resize(2);
  EXPECT_THROW((void)run_realism(request), InputError);
}

}  // namespace
}  // namespace telos::scenarios
