// Hot paths of the arm model: forward kinematics, Jacobian, one resolved-rate step.
#include <benchmark/benchmark.h>

#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"

namespace telos::models {
namespace {

std::vector<Joints> configurations(int n) {
  RandomStream rng(7);
  std::vector<Joints> qs;
  for (int i = 0; i < n; ++i) qs.push_back(telos::testing::random_configuration(rng));
  return qs;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const MicoKinematics k;
  const auto qs = configurations(256);
  LinkFrames f;
  std::size_t i = 0;
  for (auto _ : state) {
    k.link_frames(qs[i++ & 255], &f);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematicsAndJacobian(benchmark::State& state) {
  const MicoKinematics k;
  const auto qs = configurations(256);
  LinkFrames f;
  std::size_t i = 0;
  for (auto _ : state) {
    k.link_frames(qs[i++ & 255], &f);
    Jacobian j = k.jacobian(f);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_ForwardKinematicsAndJacobian);

void BM_ResolvedRateStep(benchmark::State& state) {
  // FK, Jacobian, damped least squares, every limit, integration over one tick.
  const ResolvedRateController c;
  const auto qs = configurations(256);
  ArmCommand cmd;
  cmd.twist << 0.08, -0.05, 0.03, 0.2, -0.1, 0.3;
  cmd.gripper_rate = 0.5;
  std::size_t i = 0;
  for (auto _ : state) {
    ArmState s = c.step({qs[i++ & 255], 0.5}, cmd, 0.01, 0);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ResolvedRateStep);

}  // namespace
}  // namespace telos::models
