#include "telos/scenarios/realism_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>

#include "telos/core/input_error.hpp"
#include "telos/core/memory_trace_sink.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

namespace {

RealismTrajectory recorded_trajectory(const models::TeleopLog& log,
                                      const std::vector<models::Goal>& goals,
                                      std::string participant) {
  models::require_goal_column(log, "a realism comparison");
  RealismTrajectory r;
  r.participant = std::move(participant);
  r.goal = goals[*log.rows.front().goal].pose.position;
  for (const models::LogRow& row : log.rows) {
    r.t.push_back(row.t);
    r.position.push_back(row.pose.position);
    r.command.push_back(row.user_twist.head<3>());
  }
  return r;
}

// The trace's rows at the recording's row times: the first tick at or after each multiple of
// `period_s` (rows every 5 or 6 ticks at dt = 0.01 s for 0.055 s, as irregular as recorded).
RealismTrajectory simulated_trajectory(const MemoryTraceSink& trace, const Scenario& scenario,
                                       double period_s) {
  RealismTrajectory r;
  r.participant = "simulated";
  const auto goals = scenario.scene.goal_list();
  const std::size_t goal_col = trace.column("true_goal");
  const auto& rows = trace.rows();
  if (rows.empty()) return r;
  const auto goal = models::find_goal(goals, rows.front()[goal_col]);
  r.goal = goals[goal.value_or(0)].pose.position;
  const std::array<std::size_t, 7> cols = {
      trace.column("t"),     trace.column("ee_x"),  trace.column("ee_y"), trace.column("ee_z"),
      trace.column("uh_vx"), trace.column("uh_vy"), trace.column("uh_vz")};
  double next_s = 0.0;
  for (const auto& row : rows) {
    const double t = std::stod(row[cols[0]]);
    if (t < next_s - 1e-9) continue;
    next_s += period_s;
    r.t.push_back(t);
    r.position.emplace_back(std::stod(row[cols[1]]), std::stod(row[cols[2]]),
                            std::stod(row[cols[3]]));
    r.command.emplace_back(std::stod(row[cols[4]]), std::stod(row[cols[5]]),
                           std::stod(row[cols[6]]));
  }
  return r;
}

RealismDistance distance_of(RealismStatistic s, const RealismReport& report) {
  RealismDistance d;
  d.statistic = s;
  d.recorded_n = report.recorded.of(s).size();
  d.simulated_n = report.simulated.of(s).size();
  d.ks = ks_distance(report.recorded.of(s), report.simulated.of(s));
  d.w1 = wasserstein1(report.recorded.of(s), report.simulated.of(s));
  std::size_t counted = 0;
  for (const auto& [name, own] : report.participants) {
    std::vector<double> others;
    for (const auto& [other, samples] : report.participants) {
      if (other != name) others.insert(others.end(), samples.of(s).begin(), samples.of(s).end());
    }
    if (own.of(s).empty() || others.empty()) continue;
    const double ks = ks_distance(own.of(s), others);
    const double w1 = wasserstein1(own.of(s), others);
    d.lopo_ks_mean += ks;
    d.lopo_w1_mean += w1;
    d.lopo_ks_max = std::max(d.lopo_ks_max, ks);
    d.lopo_w1_max = std::max(d.lopo_w1_max, w1);
    ++counted;
  }
  if (counted > 0) {
    d.lopo_ks_mean /= static_cast<double>(counted);
    d.lopo_w1_mean /= static_cast<double>(counted);
  }
  return d;
}

void merge(const RealismSamples& from, RealismSamples* into) {
  for (std::size_t i = 0; i < kRealismStatisticCount; ++i)
    into->values[i].insert(into->values[i].end(), from.values[i].begin(), from.values[i].end());
  for (std::size_t b = 0; b < kProgressBins; ++b) {
    into->angle_sum[b] += from.angle_sum[b];
    into->angle_count[b] += from.angle_count[b];
  }
  into->reaches += from.reaches;
  into->arrived += from.arrived;
}

}  // namespace

std::string participant_of(const std::filesystem::path& log) {
  std::string name = log.parent_path().filename().string();
  const auto cut = name.rfind("_r");
  if (cut != std::string::npos && cut + 2 < name.size() &&
      std::all_of(name.begin() + static_cast<std::ptrdiff_t>(cut + 2), name.end(),
                  [](unsigned char c) { return std::isdigit(c) != 0; })) {
    name.resize(cut);
  }
  return name;
}

RealismReport run_realism(const RealismRequest& request) {
  if (request.trials == 0) throw InputError(InputLocation("--trials"), "expected at least 1");
  const GoalFile goal_file = load_goal_file(request.goals_file, {});
  RealismReport report;
  std::map<std::string, RealismSamples> by_participant;
  for (const auto& path : request.logs) {
    const models::TeleopLog log = models::read_teleop_log(path, goal_file.goals);
    const std::string who = participant_of(path);
    add_realism_samples(recorded_trajectory(log, goal_file.goals, who), &by_participant[who]);
  }
  if (by_participant.size() < 2) {
    throw InputError(InputLocation("LOG.csv"),
                     "expected logs of at least two participants (folders <name>_rNN), got " +
                         std::to_string(by_participant.size()));
  }
  for (auto& [name, samples] : by_participant) {
    merge(samples, &report.recorded);
    report.participants.emplace_back(name, std::move(samples));
  }
  const Simulation sim(load_scenario(request.scenario, request.overrides));
  if (!(request.sample_period_s > 0.0)) {
    throw InputError(InputLocation("sample_period_s"), "expected a positive row spacing (s)");
  }
  for (std::size_t i = 0; i < request.trials; ++i) {
    MemoryTraceSink trace;
    const TrialResult result = sim.run(request.seed + i, &trace);
    report.simulated_reached += result.status.kind == TrialStatus::Kind::kGoalReached ? 1 : 0;
    add_realism_samples(simulated_trajectory(trace, sim.scenario(), request.sample_period_s),
                        &report.simulated);
  }
  for (std::size_t s = 0; s < kRealismStatisticCount; ++s) {
    report.distances.push_back(distance_of(static_cast<RealismStatistic>(s), report));
  }
  return report;
}

std::string realism_distances_csv(const RealismReport& report) {
  std::string out =
      "statistic,ks,w1,lopo_ks_mean,lopo_ks_max,lopo_w1_mean,lopo_w1_max,recorded_n,simulated_n\n";
  for (const RealismDistance& d : report.distances) {
    out += std::string(realism_statistic_name(d.statistic));
    for (const double v :
         {d.ks, d.w1, d.lopo_ks_mean, d.lopo_ks_max, d.lopo_w1_mean, d.lopo_w1_max}) {
      out += "," + format_double(v);
    }
    out += "," + std::to_string(d.recorded_n) + "," + std::to_string(d.simulated_n) + "\n";
  }
  return out;
}

std::string realism_arrivals_csv(const RealismReport& report) {
  std::string out = "source,participant,reaches,arrived,share\n";
  auto write = [&](const std::string& source, const std::string& who, const RealismSamples& s) {
    const double share =
        s.reaches > 0 ? static_cast<double>(s.arrived) / static_cast<double>(s.reaches) : 0.0;
    out += source + "," + who + "," + std::to_string(s.reaches) + "," + std::to_string(s.arrived) +
           "," + format_double(share) + "\n";
  };
  write("recorded", "all", report.recorded);
  for (const auto& [who, samples] : report.participants) write("recorded", who, samples);
  // A simulated trial arrives when it reaches its goal (the scene's tolerance, then the grasp)
  // within the time limit: coming near the goal and stalling there is not arriving.
  RealismSamples simulated;
  simulated.reaches = report.simulated.reaches;
  simulated.arrived = report.simulated_reached;
  write("simulated", "simulated", simulated);
  return out;
}

std::string realism_samples_csv(const RealismReport& report) {
  std::string out = "source,participant,statistic,value\n";
  auto write = [&](const std::string& source, const std::string& who, const RealismSamples& s) {
    for (std::size_t i = 0; i < kRealismStatisticCount; ++i) {
      const std::string name(realism_statistic_name(static_cast<RealismStatistic>(i)));
      for (const double v : s.values[i]) {
        out += source + "," + who + "," + name + "," + format_double(v) + "\n";
      }
    }
  };
  for (const auto& [who, samples] : report.participants) write("recorded", who, samples);
  write("simulated", "simulated", report.simulated);
  return out;
}

std::string realism_progress_csv(const RealismReport& report) {
  std::string out = "source,bin_low,bin_high,mean_angle,n\n";
  auto write = [&](const std::string& source, const RealismSamples& s) {
    for (std::size_t b = 0; b < kProgressBins; ++b) {
      const double lo = static_cast<double>(b) / kProgressBins;
      const double mean =
          s.angle_count[b] > 0 ? s.angle_sum[b] / static_cast<double>(s.angle_count[b]) : 0.0;
      out += source + "," + format_double(lo) + "," + format_double(lo + 1.0 / kProgressBins) +
             "," + format_double(mean) + "," + std::to_string(s.angle_count[b]) + "\n";
    }
  };
  write("recorded", report.recorded);
  write("simulated", report.simulated);
  return out;
}

}  // namespace telos::scenarios
