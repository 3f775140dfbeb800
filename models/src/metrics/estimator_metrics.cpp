#include "telos/models/metrics/estimator_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

StepRecord StepRecord::of(const Belief& belief, std::size_t true_goal) {
  TELOS_CHECK(true_goal < belief.size(), "true goal in range");
  return {belief.map_index(), belief.confidence(), belief.probability(true_goal), true_goal};
}

double step_log_loss(double p_true) { return -std::log(std::clamp(p_true, 1e-15, 1.0)); }

namespace {

struct Totals {
  std::size_t correct = 0;
  std::size_t incorrect = 0;
  std::size_t uncertain = 0;
  double log_loss = 0.0;
};

void add(const StepRecord& r, double delta1, Totals* t) {
  if (!(r.confidence > delta1)) {
    ++t->uncertain;
  } else if (r.map == r.true_goal) {
    ++t->correct;
  } else {
    ++t->incorrect;
  }
  t->log_loss += step_log_loss(r.p_true);
}

double pct(std::size_t k, std::size_t m) {
  return 100.0 * static_cast<double>(k) / static_cast<double>(m);
}

}  // namespace

EstimatorMetrics compute_metrics(std::span<const StepRecord> records, double delta1,
                                 bool probabilistic) {
  TELOS_CHECK(!records.empty(), "metrics of at least one step");
  const std::size_t m = records.size();
  EstimatorMetrics out;
  out.steps = m;
  Totals t;
  std::size_t next = 0;  // records added so far
  for (std::size_t k = 0; k < kProgressPoints; ++k) {
    // Step i sits at progress (i+1)/M; it is in the prefix for p = (k+1)/10 iff
    // 10 (i+1) <= (k+1) M, in exact integer arithmetic.
    const std::size_t upto = std::max<std::size_t>(1, (k + 1) * m / kProgressPoints);
    for (; next < upto; ++next) add(records[next], delta1, &t);
    out.correct_confident_curve[k] = pct(t.correct, next);
    out.incorrect_confident_curve[k] = pct(t.incorrect, next);
    out.uncertain_curve[k] = pct(t.uncertain, next);
    out.log_loss_curve[k] = probabilistic ? t.log_loss / static_cast<double>(next) : 0.0;
  }
  TELOS_CHECK(next == m, "the last progress point covers every step");
  out.correct_confident_pct = out.correct_confident_curve.back();
  out.incorrect_confident_pct = out.incorrect_confident_curve.back();
  out.uncertain_pct = out.uncertain_curve.back();
  if (probabilistic) out.log_loss = out.log_loss_curve.back();
  return out;
}

std::vector<MetricField> EstimatorMetrics::fields() const {
  std::vector<MetricField> f;
  f.push_back({"steps", static_cast<double>(steps)});
  f.push_back({"correct_confident_pct", correct_confident_pct});
  f.push_back({"incorrect_confident_pct", incorrect_confident_pct});
  f.push_back({"uncertain_pct", uncertain_pct});
  if (log_loss) f.push_back({"log_loss", *log_loss});
  const auto curve = [&](const char* name, const std::array<double, kProgressPoints>& c) {
    for (std::size_t k = 0; k < kProgressPoints; ++k) {
      f.push_back({std::string(name) + "_at_" + std::to_string(10 * (k + 1)), c[k]});
    }
  };
  curve("correct_confident_pct", correct_confident_curve);
  curve("incorrect_confident_pct", incorrect_confident_curve);
  curve("uncertain_pct", uncertain_curve);
  if (log_loss) curve("log_loss", log_loss_curve);
  return f;
}

}  // namespace telos::models
