#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/study_plan.hpp"

namespace telos::scenarios {

/// A subject's fitted rationality (docs/model.md) and other `training.fit` parameters, from its own
/// training trials.
struct SubjectFit {
  double beta_star = 0.0;         ///< β*
  FittedValues parameters;        ///< every other fitted value (none by default)
  double fit_log_loss = 0.0;      ///< RBII-2's mean training log-loss at the fitted values
  double default_log_loss = 0.0;  ///< … at the scenario's values (β = 1.0 by default)
  int evaluations = 0;            ///< objective evaluations of the search
  std::size_t trajectories = 0;   ///< training trajectories the fit used

  friend bool operator==(const SubjectFit&, const SubjectFit&) = default;
};

/// The study's own tables beside a sweep database's (docs/study.md): `subjects` (one row per
/// subject: group, interface, β* and its losses), `subject_params` (long format: the drawn
/// operator parameters), `subject_fit` (long format: the fitted values other than β*; empty
/// when only β is fitted), `cross_log_loss` (subject i's stage-one trials scored by RBII-2
/// with subject j's fit, Fig. 9) and `study_info` (key, value: the command that made it). Writes go
/// through the database's connection, each call one transaction.
class StudyTables {
 public:
  /// Creates the tables in `db` when absent. @pre `db` outlives this object.
  explicit StudyTables(const ResultsDatabase& db);

  /// Stores subject `subject`'s row, its drawn parameters and its fitted values.
  void write_subject(const StudyPlan& plan, std::size_t subject, const SubjectFit& fit) const;
  /// The stored fit of subject `id`, if its row is stored.
  [[nodiscard]] std::optional<SubjectFit> read_subject(const std::string& id) const;
  /// Stores row `subject` of the cross matrix: `log_loss[j]` is its stage-one log-loss under
  /// subject j's fit (β* `betas[j]`), over `trajectories` trajectories.
  void write_cross(const StudyPlan& plan, std::size_t subject, const std::vector<double>& betas,
                   const std::vector<double>& log_loss, std::size_t trajectories) const;
  /// True when subject `id`'s row of the cross matrix is stored (its stages are complete).
  [[nodiscard]] bool has_cross(const std::string& id) const;
  /// Stores `value` under `key` in `study_info` (replacing an earlier value), e.g. the command
  /// that made the study, which the report shows.
  void set_info(const std::string& key, const std::string& value) const;
  /// A canonical text dump of the study's tables, rows in key order.
  [[nodiscard]] std::string dump() const;

 private:
  const ResultsDatabase* db_;
};

}  // namespace telos::scenarios
