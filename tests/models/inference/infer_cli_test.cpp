// `telos infer`, `telos fit-beta` and `telos fit` end to end: every bad input gives one line naming
// the file and line, a non-zero exit, and leaves no output file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kGoals =
    "goals:\n"
    "  - {name: A, position: [0.4, 0.2, 0.0]}\n"
    "  - {name: B, position: [0.4, -0.3, 0.0]}\n"
    "  - {name: C, position: [0.2, 0.0, 0.3], rpy: [0, 1.5707963267948966, 0]}\n"
    "inference:\n"
    "  delta: 0.1\n";

constexpr const char* kLog =
    "t,x,y,z,vx,vy,vz,mode,goal\n"
    "0.0,0,0,0,0.1,0.05,0,translation,A\n"
    "0.1,0.01,0.005,0,0.1,0.05,0,translation,A\n"
    "0.2,0.02,0.01,0,0.1,0.05,0,translation,A\n"
    "0.3,0.03,0.015,0,0,-0.1,0,translation,B\n";

struct Result {
  int exit_code = 0;
  std::string output;  // stdout and stderr
};

class InferCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("telos_infer_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("goals.yaml", kGoals);
    write("log.csv", kLog);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Result run(const std::string& args) const {
    const std::string out = path("cli_output.txt");
    const std::string cmd =
        "cd '" + dir_.string() + "' && '" + TELOS_BINARY + "' " + args + " > '" + out + "' 2>&1";
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(out);
    std::stringstream s;
    s << in.rdbuf();
    r.output = s.str();
    fs::remove(out);
    return r;
  }

  // Runs infer with both outputs requested and checks the failure: non-zero exit, exactly one
  // line of output equal to "telos: <expected>", and nothing written.
  void expect_failure(const std::string& args, const std::string& expected) const {
    const Result r = run(args + " --out beliefs.csv --summary summary.json");
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "telos: " + expected + "\n");
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name == "goals.yaml" || name == "log.csv" || name == "bad.yaml" ||
                  name == "bad.csv")
          << "left behind: " << name;
    }
  }

  fs::path dir_;
};

TEST_F(InferCli, WritesBeliefsAndSummary) {
  const Result r = run("infer --goals goals.yaml log.csv --out beliefs.csv --summary summary.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rbii-2"));
  std::ifstream beliefs(path("beliefs.csv"));
  std::string header;
  std::getline(beliefs, header);
  EXPECT_EQ(header, "t,estimator,map,confidence,p_A,p_B,p_C,beta_mean");
  int rows = 0;
  for (std::string line; std::getline(beliefs, line);) ++rows;
  EXPECT_EQ(rows, 4 * 5);  // 4 steps × 5 estimators
  std::ifstream summary(path("summary.json"));
  std::stringstream s;
  s << summary.rdbuf();
  EXPECT_THAT(s.str(), HasSubstr("\"rbii-2.log_loss\""));
  EXPECT_THAT(s.str(), HasSubstr("\"rbii-2.log_loss_at_100\""));
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
  }
}

TEST_F(InferCli, FitBetaPrintsBetaStarAndTheDefaultsLoss) {
  const Result r = run("fit-beta --goals goals.yaml log.csv log.csv --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("beta* = "));
  EXPECT_THAT(r.output, HasSubstr("beta  = 1  mean log-loss"));
  // The same seed gives the same β*.
  EXPECT_EQ(run("fit-beta --goals goals.yaml log.csv log.csv --seed 3").output, r.output);
}

// Commands straight at B in a log labelled A: the more rational the operator, the less likely
// the log, so β* sits near 0, the lower end of the search, and fit-beta says the range bounds it.
// Commands at the labelled goal are not at an end and get no such line.
TEST_F(InferCli, FitBetaSaysWhenBetaStarIsAtAnEndOfItsRange) {
  write("away.csv",
        "t,x,y,z,vx,vy,vz,mode,goal\n"
        "0.0,0,0,0,0.4,-0.3,0,translation,A\n"
        "0.1,0.04,-0.03,0,0.4,-0.3,0,translation,A\n"
        "0.2,0.08,-0.06,0,0.4,-0.3,0,translation,A\n"
        "0.3,0.12,-0.09,0,0.4,-0.3,0,translation,A\n");
  const Result away = run("fit-beta --goals goals.yaml away.csv away.csv --seed 3");
  ASSERT_EQ(away.exit_code, 0) << away.output;
  EXPECT_THAT(away.output, HasSubstr("beta* is at the lower end of the search range"));
  EXPECT_THAT(away.output, Not(HasSubstr("upper end")));
  const Result r = run("fit-beta --goals goals.yaml log.csv log.csv --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("end of the search range"))) << r.output;
}

TEST_F(InferCli, FitBetaNeedsLabels) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n");
  const Result r = run("fit-beta --goals goals.yaml bad.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.output,
            "telos: bad.csv:1: expected a 'goal' column: fitting β needs the true "
            "goal of every row\n");
}

// The text of `"key": value` as the JSON writer prints it, from the first occurrence of `key`
// after `after` in `text` (empty when absent).
std::string json_entry(const std::string& text, const std::string& after, const std::string& key) {
  const std::size_t from = text.find(after);
  if (from == std::string::npos) return "";
  const std::size_t at = text.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return "";
  return text.substr(at, text.find_first_of(",\n", at) - at);
}

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(InferCli, FitWritesAFitThatInferApplies) {
  const std::string args =
      "fit --goals goals.yaml log.csv log.csv log.csv --params beta,switch_rate_hz --folds 3 "
      "--seed 4 --out fit.json";
  const Result r = run(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rbii-2 fitted to 3 logs (12 steps), 3 folds, seed 4"));
  EXPECT_THAT(r.output, HasSubstr("mean held-out log-loss: fitted "));
  EXPECT_EQ(run(args).output, r.output);  // seeded: the same fit again
  const std::string fit = read_text(path("fit.json"));
  const std::string beta = json_entry(fit, "\"parameters\"", "beta");
  const std::string rate = json_entry(fit, "\"parameters\"", "switch_rate_hz");
  ASSERT_FALSE(beta.empty()) << fit;
  ASSERT_FALSE(rate.empty()) << fit;
  EXPECT_THAT(fit, HasSubstr("\"held_out_loss\": "));
  EXPECT_THAT(fit, HasSubstr("\"at_lower_bound\": "));
  // infer --params runs with exactly the fitted values (and reports the switch rate it uses).
  const Result applied =
      run("infer --goals goals.yaml log.csv --params fit.json --summary summary.json");
  ASSERT_EQ(applied.exit_code, 0) << applied.output;
  const std::string summary = read_text(path("summary.json"));
  EXPECT_EQ(json_entry(summary, "\"inference\"", "beta"), beta);
  EXPECT_EQ(json_entry(summary, "\"inference\"", "switch_rate_hz"), rate);
}

// memory_cost_scale alone fits the memory baseline; infer --params gives memory that λ.
TEST_F(InferCli, FitsTheMemoryCostScaleAndAdaptiveParameters) {
  Result r =
      run("fit --goals goals.yaml log.csv log.csv log.csv --params memory_cost_scale --folds 3 "
          "--out memory.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("memory fitted to 3 logs (12 steps), 3 folds, seed 1"));
  const std::string fit = read_text(path("memory.json"));
  EXPECT_THAT(fit, HasSubstr("\"estimator\": \"memory\""));
  const std::string lambda = json_entry(fit, "\"parameters\"", "memory_cost_scale");
  ASSERT_FALSE(lambda.empty()) << fit;
  r = run("infer --goals goals.yaml log.csv --params memory.json --summary summary.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(json_entry(read_text(path("summary.json")), "\"inference\"", "memory_cost_scale"),
            lambda);
  r =
      run("fit --goals goals.yaml log.csv log.csv --params switch_rate_hz,beta_grid_max --folds 2 "
          "--estimator rbii-2-adaptive --out adaptive.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rbii-2-adaptive fitted to 2 logs"));
  EXPECT_THAT(read_text(path("adaptive.json")), HasSubstr("\"estimator\": \"rbii-2-adaptive\""));
  // RBII-2's progress weight, on the median of the logs' losses.
  r =
      run("fit --goals goals.yaml log.csv log.csv log.csv --params progress_beta --folds 3 "
          "--loss median --out progress.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("every loss below is the median over logs"));
  EXPECT_FALSE(
      json_entry(read_text(path("progress.json")), "\"parameters\"", "progress_beta").empty());
}

// rbii-2-adaptive's rows carry its posterior mean of β, the others leave the column empty; on a
// grid of one point (β = 2.5) the mean is that point at every step (up to rounding).
TEST_F(InferCli, BeliefsCarryTheAdaptiveEstimatorsBetaMean) {
  const Result r =
      run("infer --goals goals.yaml log.csv --out beliefs.csv --set inference.beta_grid_points=1 "
          "--set inference.beta_grid_min=2.5 --set inference.beta_grid_max=2.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream beliefs(path("beliefs.csv"));
  std::string line;
  std::getline(beliefs, line);
  int adaptive_rows = 0;
  while (std::getline(beliefs, line)) {
    const std::string last = line.substr(line.rfind(',') + 1);
    if (line.find(",rbii-2-adaptive,") != std::string::npos) {
      EXPECT_NEAR(std::stod(last), 2.5, 1e-12) << line;  // Σ_k P(k) β_k, P(k) = 1 up to rounding
      ++adaptive_rows;
    } else {
      EXPECT_EQ(last, "") << line;
    }
  }
  EXPECT_EQ(adaptive_rows, 4);
  // On the default grid it stays inside the grid's range [0.05, 20].
  ASSERT_EQ(run("infer --goals goals.yaml log.csv --out beliefs.csv").exit_code, 0);
  std::ifstream again(path("beliefs.csv"));
  std::getline(again, line);
  while (std::getline(again, line)) {
    if (line.find(",rbii-2-adaptive,") == std::string::npos) continue;
    const double b = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_GE(b, 0.05);
    EXPECT_LE(b, 20.0);
  }
}

TEST_F(InferCli, FitAndParamsRejectBadInput) {
  Result r = run("fit --goals goals.yaml log.csv log.csv --params beta,gamma --folds 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "telos: --params: unknown parameter 'gamma'; expected one or more of: beta, "
            "switch_rate_hz, kappa, window_s, idle_action_weight, idle_switch_scale, "
            "memory_cost_scale, beta_grid_min, beta_grid_max, progress_beta\n");
  r = run("fit --goals goals.yaml log.csv log.csv --params beta,memory_cost_scale --folds 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "telos: --params: rbii-2 does not read 'memory_cost_scale'; its fittable parameters: "
            "beta, switch_rate_hz, kappa, window_s, idle_action_weight, idle_switch_scale, "
            "progress_beta\n");
  r = run("fit --goals goals.yaml log.csv log.csv --params kappa --estimator amnesic --folds 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "telos: --estimator: expected memory, rbii-1, rbii-2 or rbii-2-adaptive, got "
            "'amnesic'\n");
  r = run("fit --goals goals.yaml log.csv log.csv --params beta --folds 2 --loss max");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "telos: --loss: expected mean or median, got 'max'\n");
  r = run("fit --goals goals.yaml log.csv log.csv --params beta --folds 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "telos: --folds: expected at least as many logs as folds (3), got 2 logs\n");
  write("bad.json", "{\"parameters\": {\"beta\": \"x\"}}");
  r = run("infer --goals goals.yaml log.csv --params bad.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "telos: bad.json: parameters.beta: expected a finite number, got \"x\"\n");
  write("bad.json", "{\"parameters\": {\"beta\": -1}}");
  r = run("infer --goals goals.yaml log.csv --params bad.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "telos: bad.json: inference.beta: expected a finite value >= 0, got -1\n");
}

TEST_F(InferCli, MissingColumn) {
  write("bad.csv", "t,x,y,z,vx,vy\n0,0,0,0,1,0\n");
  expect_failure("infer --goals goals.yaml bad.csv", "bad.csv:1: missing required column 'vz'");
}

TEST_F(InferCli, UnknownOrDuplicateColumnOrHalfAQuaternion) {
  write("bad.csv", "t,x,y,z,vx,vy,vz,speed\n0,0,0,0,1,0,0,3\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:1: column 8 'speed': unknown column; expected t, x, y, z, qw, qx, qy, "
                 "qz, vx, vy, vz, wx, wy, wz, mode or goal (or map it with --columns name=column)");
  write("bad.csv", "t,x,y,z,vx,vy,vz,x\n0,0,0,0,1,0,0,3\n");
  expect_failure("infer --goals goals.yaml bad.csv", "bad.csv:1: column 8 'x': duplicate column");
  write("bad.csv", "t,x,y,z,qw,qx,vx,vy,vz\n0,0,0,0,1,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:1: expected all of qw, qx, qy, qz or none of them");
}

TEST_F(InferCli, NotANumber) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.1,abc,0,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 2 'x': expected a number, got 'abc'");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.1,0,0,0,,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 5 'vx': expected a number, got ''");
}

TEST_F(InferCli, NanAndInf) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.1,0,nan,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 3 'y': expected a finite number, got 'nan'");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.1,0,0,0,1,-inf,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 6 'vy': expected a finite number, got '-inf'");
}

// Positions beyond 1 km and commands beyond 1000 m/s or rad/s are a located error, never an
// overflow in the likelihoods.
TEST_F(InferCli, PositionsAndCommandsBeyondTheirBound) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.1,1e200,0,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 2 'x': expected a value within +-1000 m, got 1e+200");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,-1000.5,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:2: column 4 'z': expected a value within +-1000 m, got -1000.5");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,1e300\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:2: column 7 'vz': expected a value within +-1000 m/s, got 1e+300");
  // A goal beyond the bound, in the file or by --set.
  write("bad.yaml", "goals:\n  - {name: A, position: [1e200, 0, 0]}\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:2:25: goals[0].position: expected coordinates within +-1000 m, got "
                 "[1e+200, 0, 0]");
  const Result r = run("infer --goals goals.yaml log.csv --set 'goals[1].position=[0,0,-2e3]'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "telos: --set goals[1].position: expected coordinates within +-1000 m, got [0, 0, "
            "-2000]\n");
  // 1000 m itself is accepted.
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,1000,0,0,1,0,0\n");
  EXPECT_EQ(run("infer --goals goals.yaml bad.csv").exit_code, 0);
}

// A goal file is as strict as a scenario file: an unknown key (a typo) is named with the keys
// it could have been, in the file or given by --set.
TEST_F(InferCli, GoalFileRejectsUnknownKeys) {
  write("bad.yaml", std::string(kGoals) + "inferance: {delta: 0.5}\n");
  const Result r = run("infer --goals bad.yaml log.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("telos: bad.yaml:7:1: inferance: unknown key; expected one "
                                  "of: goals, inference, "));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
  const Result set = run("infer --goals goals.yaml log.csv --set foo=1 --out b.csv");
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_THAT(set.output,
              HasSubstr("telos: --set foo: unknown key; expected one of: goals, inference"));
  EXPECT_FALSE(fs::exists(dir_ / "b.csv"));
  const Result fit = run("fit-beta --goals goals.yaml log.csv --set foo=1");
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_THAT(fit.output, HasSubstr("--set foo"));
}

TEST_F(InferCli, TimeGoingBackwards) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0.2,0,0,0,1,0,0\n0.1,0,0,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:4: column 1 't': expected a time after the previous row's 0.2 s, got "
                 "0.1");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0,0\n0,0,0,0,1,0,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 1 't': expected a time after the previous row's 0 s, got 0");
}

TEST_F(InferCli, UnknownGoalOrMode) {
  write("bad.csv", "t,x,y,z,vx,vy,vz,goal\n0,0,0,0,1,0,0,A\n0.1,0,0,0,1,0,0,Z\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:3: column 8 'goal': unknown goal 'Z'; expected one of: A, B, C");
  write("bad.csv", "t,x,y,z,vx,vy,vz,mode\n0,0,0,0,1,0,0,turbo\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:2: column 8 'mode': unknown mode 'turbo'; expected one of: full, "
                 "translation, wrist, finger, forward-back, left-right, up-down, "
                 "lateral-orientation, vertical-orientation, wrist-orientation");
}

TEST_F(InferCli, WrongFieldCount) {
  write("bad.csv", "t,x,y,z,vx,vy,vz\n0,0,0,0,1,0\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:2: expected 7 comma-separated fields as in the header, got 6");
}

TEST_F(InferCli, EmptyFileOrNoRows) {
  write("bad.csv", "");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:1: expected a header line naming the columns (t, x, y, z, vx, vy, vz, "
                 "...); the file is empty");
  write("bad.csv", "t,x,y,z,vx,vy,vz\n");
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:2: expected at least one data row after the header");
}

TEST_F(InferCli, GoalFileWithoutGoals) {
  write("bad.yaml", "goals: []\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:1:8: goals: expected at least one goal");
  write("bad.yaml", "inference: {delta: 0.1}\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:1:1: (top level): missing required key 'goals'");
}

TEST_F(InferCli, DuplicateGoalNames) {
  write("bad.yaml",
        "goals:\n  - {name: A, position: [0, 0, 0]}\n  - {name: A, position: [1, 0, 0]}\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:3:12: goals[1].name: duplicate goal name 'A'");
}

TEST_F(InferCli, OutOfRangeParameters) {
  const std::string goals =
      "goals:\n  - {name: A, position: [0.4, 0.2, 0.0]}\n  - {name: B, position: [0.4, -0.3, "
      "0.0]}\n  - {name: C, position: [0.2, 0.0, 0.3]}\n";
  write("bad.yaml", goals + "inference:\n  delta: 0.7\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:6:10: inference.delta: expected a value in [0, 0.666667] for 3 goals, "
                 "got 0.7");
  write("bad.yaml", goals + "inference:\n  beta: -1\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:6:9: inference.beta: expected a finite value >= 0, got -1");
  write("bad.yaml", goals + "inference:\n  delta1: 0.9\n  delta2: 0.9\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:7:11: inference.delta2: expected a value in (delta1, 1] = (0.9, 1], "
                 "got 0.9");
  write("bad.yaml", goals + "inference:\n  window_s: 0\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:6:13: inference.window_s: expected a finite time > 0 (s), got 0");
  write("bad.yaml", goals + "inference:\n  prior: [1, 0, 2]\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:6:14: inference.prior[1]: expected a finite weight > 0, got 0");
  // One goal: the default Δ = 0.1 is outside [0, 0].
  write("bad.yaml", "goals:\n  - {name: A, position: [0.4, 0.2, 0.0]}\n");
  expect_failure("infer --goals bad.yaml log.csv",
                 "bad.yaml:2:3: inference.delta: expected a value in [0, 0] for 1 goal, got 0.1 "
                 "(the default value; set it in an 'inference' section or with --set)");
}

TEST_F(InferCli, OutOfRangeOverride) {
  const Result r = run("infer --goals goals.yaml log.csv --set inference.delta=0.9 --out b.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("inference.delta: expected a value in [0, 0.666667]"));
  EXPECT_FALSE(fs::exists(dir_ / "b.csv"));
  // A valid override is applied.
  EXPECT_EQ(run("infer --goals goals.yaml log.csv --set inference.beta=3").exit_code, 0);
}

// The log's rows under other column names, with columns of their own, in another order.
constexpr const char* kRenamedLog =
    "time,pos_x,pos_y,pos_z,cmd_x,cmd_y,cmd_z,note,mode,intent\n"
    "0.0,0,0,0,0.1,0.05,0,a,translation,A\n"
    "0.1,0.01,0.005,0,0.1,0.05,0,b,translation,A\n"
    "0.2,0.02,0.01,0,0.1,0.05,0,c,translation,A\n"
    "0.3,0.03,0.015,0,0,-0.1,0,d,translation,B\n";
constexpr const char* kColumns =
    "--columns t=time,x=pos_x,y=pos_y,z=pos_z,vx=cmd_x,vy=cmd_y,vz=cmd_z,goal=intent";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(InferCli, ColumnsMapAnotherCsvToTheSameBeliefs) {
  write("mine.csv", kRenamedLog);
  ASSERT_EQ(run("infer --goals goals.yaml log.csv --out a.csv").exit_code, 0);
  const Result r = run(std::string("infer --goals goals.yaml mine.csv --out b.csv ") + kColumns);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(dir_ / "a.csv"), read_text(dir_ / "b.csv"));
  // Without the map the file's own names are unknown.
  EXPECT_THAT(run("infer --goals goals.yaml mine.csv").output,
              HasSubstr("mine.csv:1: column 1 'time': unknown column"));
}

TEST_F(InferCli, BadColumnsName) {
  expect_failure("infer --goals goals.yaml log.csv --columns speed=cmd_x",
                 "--columns: 'speed=cmd_x': unknown log column 'speed'; expected t, x, y, z, qw, "
                 "qx, qy, qz, vx, vy, vz, wx, wy, wz, mode or goal");
  expect_failure("infer --goals goals.yaml log.csv --columns x",
                 "--columns: 'x': expected name=column, e.g. x=ee_x");
  expect_failure("infer --goals goals.yaml log.csv --columns x=a,x=b",
                 "--columns: 'x=b': log column 'x' is mapped twice");
  expect_failure("infer --goals goals.yaml log.csv --columns x=pos_x",
                 "--columns: 'x=pos_x': the header of log.csv has no column 'pos_x'");
  // A malformed row of a mapped file still names its line and the log column.
  write("bad.csv", "time,pos_x,pos_y,pos_z,cmd_x,cmd_y,cmd_z\n0,0,0,0,1,0,0\n0.1,0,zero,0,1,0,0\n");
  expect_failure(
      "infer --goals goals.yaml bad.csv --columns t=time,x=pos_x,y=pos_y,z=pos_z,vx=cmd_x,vy=cmd_y,"
      "vz=cmd_z",
      "bad.csv:3: column 3 'pos_y': expected a number, got 'zero'");
}

// A trace (recognised by t, q1, ee_x, uh_vx): its other columns are ignored, every
// inference-rate tick becomes a step, and a bad row names its line.
TEST_F(InferCli, ReadsATraceAndNamesTheLineOfABadRow) {
  std::string trace = "t,q1,gripper,ee_x,ee_y,ee_z,mode,uh_vx,uh_vy,uh_vz,true_goal,operator\n";
  for (int i = 0; i < 25; ++i) {
    trace += std::to_string(i) + "e-2,0.5,0," + std::to_string(0.001 * i) +
             ",0,0,translation,0.1,0,0," + (i < 15 ? "A" : "B") + ",moving\n";
  }
  write("trace.csv", trace);
  const Result r = run("infer --goals goals.yaml trace.csv --out b.csv --summary s.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 steps (a trace's inference ticks)"));  // ticks 0, 10, 20
  const std::string beliefs = read_text(dir_ / "b.csv");
  EXPECT_THAT(beliefs, HasSubstr("\n0.1,rbii-1,"));
  EXPECT_THAT(beliefs, HasSubstr("\n0.2,rbii-1,"));
  EXPECT_THAT(beliefs, Not(HasSubstr("\n0.05,")));
  const std::string summary = read_text(dir_ / "s.json");
  EXPECT_THAT(summary, HasSubstr("\"log_format\": \"trace\""));
  EXPECT_THAT(summary, HasSubstr("\"inference_period\": 10"));
  // The change of intent at tick 15 is first seen by the step at tick 20.
  EXPECT_THAT(summary, HasSubstr("\"changes\": [\n        {\n          \"time_s\": 0.2,\n"
                                 "          \"goal\": \"B\""));
  for (const char* f : {"trace.csv", "b.csv", "s.json"}) fs::remove(dir_ / f);
  trace.replace(trace.find("\n2e-2,0.5,0,"), 12, "\n2e-2,0.5,0,x");
  write("bad.csv", trace);
  expect_failure("infer --goals goals.yaml bad.csv",
                 "bad.csv:4: column 4 'ee_x': expected a number, got 'x0.002000'");
}

// infer's summary has run's layout: version, status, metrics with "<e>.<metric>" keys whose
// progress curves run from _at_10 to _at_100 in order, provenance, then infer's own keys.
TEST_F(InferCli, SummaryHasTheLayoutOfARunsSummary) {
  ASSERT_EQ(
      run("infer --goals goals.yaml log.csv --summary s.json --set inference.beta=2").exit_code, 0);
  const std::string s = read_text(dir_ / "s.json");
  const auto at = [&](const std::string& key) {
    const auto p = s.find("\"" + key + "\"");
    EXPECT_NE(p, std::string::npos) << key;
    return p;
  };
  EXPECT_LT(at("version"), at("status"));
  EXPECT_LT(at("status"), at("metrics"));
  EXPECT_LT(at("metrics"), at("provenance"));
  EXPECT_LT(at("provenance"), at("infer"));
  EXPECT_LT(at("rbii-2.log_loss_at_10"), at("rbii-2.log_loss_at_20"));
  EXPECT_LT(at("rbii-2.log_loss_at_90"), at("rbii-2.log_loss_at_100"));
  EXPECT_LT(at("amnesic.steps"), at("rbii-2.steps"));
  EXPECT_THAT(s, HasSubstr("\"status\": \"labelled\""));
  EXPECT_THAT(s, HasSubstr("\"task.intent_changes\": 1"));
  EXPECT_THAT(s, HasSubstr("\"set\": {\n      \"inference.beta\": \"2\"\n    }"));
  EXPECT_THAT(s, HasSubstr("\"command\": [\n      \"telos\",\n      \"infer\","));
  EXPECT_THAT(s, HasSubstr("\"goal\": \"A\",\n      \"changed\": true"));
  EXPECT_THAT(s, HasSubstr("\"time_s\": 0.3,\n          \"goal\": \"B\""));
}

}  // namespace
