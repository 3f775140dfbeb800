#include "telos/planners/plan_store.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "planners/plan_test_support.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/planners/plan_cache.hpp"

namespace telos::planners {
namespace {

namespace fs = std::filesystem;
using telos::testing::goal_request;

/// A fresh folder under the system's temporary folder, removed at the end of the test.
class PlanStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("telos-plan-store-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  }

  fs::path dir_;
  const ReferencePlanner planner_{models::CollisionModel::make(telos::testing::tabletop_scene(4))};
};

void expect_same_trajectory(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.ik_solutions, b.ik_solutions);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.approach_configuration.has_value(), b.approach_configuration.has_value());
  if (a.approach_configuration) {
    EXPECT_EQ(*a.approach_configuration, *b.approach_configuration);
  }
  ASSERT_TRUE(a.trajectory && b.trajectory);
  const auto sa = a.trajectory->samples();
  const auto sb = b.trajectory->samples();
  ASSERT_EQ(sa.size(), sb.size());
  EXPECT_EQ(a.trajectory->approach_start(), b.trajectory->approach_start());
  EXPECT_EQ(a.trajectory->waypoints(), b.trajectory->waypoints());
  EXPECT_EQ(a.trajectory->waypoint_times(), b.trajectory->waypoint_times());
  EXPECT_EQ(a.trajectory->dt(), b.trajectory->dt());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    // Bit for bit: the same doubles, not merely close ones.
    ASSERT_EQ(std::memcmp(&sa[i].time_s, &sb[i].time_s, sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(sa[i].q.data(), sb[i].q.data(), sizeof(double) * 6), 0) << i;
    ASSERT_EQ(std::memcmp(sa[i].end_effector.orientation.coeffs().data(),
                          sb[i].end_effector.orientation.coeffs().data(), sizeof(double) * 4),
              0)
        << i;
    ASSERT_EQ(std::memcmp(&sa[i].arc_length_m, &sb[i].arc_length_m, sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(sa[i].end_effector.position.data(), sb[i].end_effector.position.data(),
                          sizeof(double) * 3),
              0)
        << i;
  }
}

TEST_F(PlanStoreTest, APlanSavedIsLoadedBitForBitAndASecondCacheDoesNotPlan) {
  const auto request = goal_request(planner_.model().scene(), 0, 7);
  const auto store = std::make_shared<const PlanStore>(dir_);
  PlanCache cold(store);
  const auto planned = cold.get(planner_, request);
  EXPECT_EQ(cold.plans_computed(), 1U);
  EXPECT_EQ(cold.plans_loaded(), 0U);
  EXPECT_TRUE(fs::exists(store->path(PlanCache::key(planner_, request))));

  PlanCache warm(store);
  const auto loaded = warm.get(planner_, request);
  EXPECT_EQ(warm.plans_computed(), 0U);
  EXPECT_EQ(warm.plans_loaded(), 1U);
  expect_same_trajectory(*planned, *loaded);
}

TEST_F(PlanStoreTest, AChangedRequestOrSceneIsAMiss) {
  const auto store = std::make_shared<const PlanStore>(dir_);
  const auto request = goal_request(planner_.model().scene(), 0, 7);
  PlanCache first(store);
  (void)first.get(planner_, request);

  PlanRequest slower = request;
  slower.timing.velocity_scale = 0.4;  // any planning input changes the key
  EXPECT_FALSE(store->load(PlanCache::key(planner_, slower), slower).has_value());
  const ReferencePlanner three(models::CollisionModel::make(telos::testing::tabletop_scene(3)));
  EXPECT_FALSE(store->load(PlanCache::key(three, request), request).has_value());

  PlanCache second(store);
  (void)second.get(planner_, slower);
  EXPECT_EQ(second.plans_computed(), 1U);
  EXPECT_EQ(second.plans_loaded(), 0U);
}

TEST_F(PlanStoreTest, ACorruptOrTruncatedFileIsIgnoredAndReplaced) {
  const auto store = std::make_shared<const PlanStore>(dir_);
  const auto request = goal_request(planner_.model().scene(), 1, 3);
  const PlanKey key = PlanCache::key(planner_, request);
  PlanCache first(store);
  const auto planned = first.get(planner_, request);
  const std::string good = bytes_of(store->path(key));
  ASSERT_GT(good.size(), 100U);

  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  for (const std::string& bad : {flipped, good.substr(0, good.size() - 9), std::string("x")}) {
    write(store->path(key), bad);
    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(store->load(key, request).has_value());
    const std::string warning = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(warning.find(store->path(key).string()), std::string::npos) << warning;
    EXPECT_EQ(std::count(warning.begin(), warning.end(), '\n'), 1) << warning;
  }
  // The next cache plans again and writes a good file over the bad one.
  ::testing::internal::CaptureStderr();
  PlanCache second(store);
  expect_same_trajectory(*planned, *second.get(planner_, request));
  (void)::testing::internal::GetCapturedStderr();
  EXPECT_EQ(second.plans_computed(), 1U);
  EXPECT_EQ(bytes_of(store->path(key)), good);
}

TEST_F(PlanStoreTest, EveryTickIsStoredSoAPlanFileHoldsItsSamples) {
  // A file holds every tick's sample (15 doubles: time, q, position, orientation, arc length),
  // read back as it is, not sampled again.
  const auto store = std::make_shared<const PlanStore>(dir_);
  const auto request = goal_request(planner_.model().scene(), 2, 5);
  PlanCache cache(store);
  const auto planned = cache.get(planner_, request);
  ASSERT_TRUE(planned->trajectory);
  const std::size_t samples = planned->trajectory->samples().size();
  ASSERT_GT(samples, 10U);
  EXPECT_GT(bytes_of(store->path(PlanCache::key(planner_, request))).size(), samples * 15 * 8);
}

TEST_F(PlanStoreTest, AFileOfAnotherFormatIsStaleAndSilentlyReplaced) {
  // An older build's file (format 1 held the waypoints only) is never read, and not reported:
  // it is planned again and replaced like any other build's.
  const auto store = std::make_shared<const PlanStore>(dir_);
  const auto request = goal_request(planner_.model().scene(), 1, 3);
  const PlanKey key = PlanCache::key(planner_, request);
  fs::create_directories(dir_);
  std::string older = "telosPLN";
  older.append("\x01\0\0\0\0\0\0\0", 8);
  older.append(200, '\0');
  write(store->path(key), older);
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(store->load(key, request).has_value());
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  PlanCache cache(store);
  (void)cache.get(planner_, request);
  EXPECT_EQ(cache.plans_computed(), 1U);
  EXPECT_NE(bytes_of(store->path(key)), older);
}

TEST_F(PlanStoreTest, EveryFlippedBitIsCaughtAndTheFileIgnored) {
  // The checksum covers every byte before it, the samples included: one bit flipped anywhere in
  // the file makes it unusable (never a wrong plan), reported in one line.
  const auto store = std::make_shared<const PlanStore>(dir_);
  const auto request = goal_request(planner_.model().scene(), 0, 7);
  const PlanKey key = PlanCache::key(planner_, request);
  PlanCache cache(store);
  (void)cache.get(planner_, request);
  const std::string good = bytes_of(store->path(key));
  ASSERT_GT(good.size(), 100U);
  EXPECT_TRUE(rc::check("a flipped bit is never loaded", [&](std::uint64_t seed) {
    RandomStream rng(seed);
    std::string bad = good;
    const std::size_t at = rng.below(good.size());
    bad[at] = static_cast<char>(bad[at] ^ (1 << rng.below(8)));
    write(store->path(key), bad);
    ::testing::internal::CaptureStderr();
    const bool loaded = store->load(key, request).has_value();
    const std::string warning = ::testing::internal::GetCapturedStderr();
    RC_ASSERT(!loaded);
    // The format word is the only place where a flip makes the file another build's (silent).
    const bool format_word = at >= 8 && at < 16;
    RC_ASSERT(format_word || std::count(warning.begin(), warning.end(), '\n') == 1);
  }));
}

TEST_F(PlanStoreTest, TheEnvironmentNamesTheFolderOrDisablesTheStore) {
  const char* saved = std::getenv("TELOS_PLAN_CACHE");
  const std::string restore = saved ? saved : "";
  ::setenv("TELOS_PLAN_CACHE", dir_.c_str(), 1);
  ASSERT_NE(PlanStore::from_environment(), nullptr);
  EXPECT_EQ(PlanStore::from_environment()->directory(), dir_);
  PlanStore::disable_for_process();
  EXPECT_EQ(PlanStore::from_environment(), nullptr);
  ::unsetenv("TELOS_PLAN_CACHE");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string xdg_restore = xdg ? xdg : "";
  ::setenv("XDG_CACHE_HOME", "/nonexistent-cache", 1);
  EXPECT_EQ(PlanStore::environment_directory(), fs::path("/nonexistent-cache/telos/plans"));
  if (xdg) {
    ::setenv("XDG_CACHE_HOME", xdg_restore.c_str(), 1);
  } else {
    ::unsetenv("XDG_CACHE_HOME");
  }
  if (saved) ::setenv("TELOS_PLAN_CACHE", restore.c_str(), 1);
}

}  // namespace
}  // namespace telos::planners
