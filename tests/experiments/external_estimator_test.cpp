// tiplab sensors / tiplab score (issue 16 item 3): the sensor CSV of a case reads back to the
// very samples, a built-in estimator run on them outside the runner and scored from its CSV
// gets the run's metrics exactly, and bad estimate files are clear errors with exit code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "common/files.h"
#include "estimation/estimator_factory.h"
#include "experiments/case_inputs.h"
#include "experiments/experiment.h"
#include "sensors/sensor_csv.h"

#include "../common/run_tiplab.h"

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kExperiment =
    std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data/external_experiment.yaml";

using Result = testing::TiplabResult;

Result Sh(const std::string& args, const fs::path& log) {
  return testing::RunTiplab(args, log.string());
}

class External : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("tiplab_external_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const Result r = Sh("run " + kExperiment + " --out " + Run() + " --threads 1 --quiet --no-plots",
                        root_ / "run.log");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result s = Sh("sensors " + Run() + " --case 0 --out " + (root_ / "sensors.csv").string(),
                        root_ / "sensors.log");
    ASSERT_EQ(s.exit_code, 0) << s.output;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string Run() { return (root_ / "run").string(); }

  // The estimates of estimator `k` of case 0 computed from the sensor CSV, as an estimate CSV.
  static std::string EstimateCsvFromSensorCsv(std::size_t k) {
    const ExperimentSpec e = LoadExperiment(kExperiment);
    CaseInputs c = ResolveCase(e, CaseOf(e, 0));
    const std::vector<SensorSample> samples =
        ParseSensorCsv(ReadWholeFile((root_ / "sensors.csv").string()), "sensors.csv");
    const ExcavatorKinematics kin(c.estimator_model);
    auto est = MakeEstimator(c.estimators[k].name, c.estimators[k].params, kin);
    std::string csv = "t,x,y,warning,valid\n";
    for (const SensorSample& s : samples) {
      const Estimate x = est->update(s);
      csv += fmt::format("{:.17g},{:.17g},{:.17g},{},{}\n", s.time, x.point.x(), x.point.y(),
                         int(x.warning), int(x.valid));
    }
    return csv;
  }

  Result Score(const std::string& csv_text, const std::string& label, const std::string& extra = "") {
    const fs::path csv = root_ / (label + ".csv");
    std::ofstream(csv) << csv_text;
    return Sh("score " + Run() + " " + csv.string() + " --label " + label + " " + extra,
              root_ / (label + ".log"));
  }

  static fs::path root_;
};

fs::path External::root_;

TEST_F(External, BuiltInEstimatorsThroughTheCsvGetTheRunsMetricsExactly) {
  std::ifstream in(Run() + "/cases/case_000000.json");
  const nlohmann::json run = nlohmann::json::parse(in);
  const auto& ests = run.at("estimators");
  ASSERT_EQ(ests.size(), 2u);
  for (std::size_t k = 0; k < ests.size(); ++k) {
    const std::string label = ests[k].at("label");
    const fs::path out = root_ / (label + "_metrics.json");
    const Result r = Score(EstimateCsvFromSensorCsv(k), label, "--out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream m(out);
    const nlohmann::json scored = nlohmann::json::parse(m);
    // Every metric, warnings included, the same number: the CSV carries 17 digits both ways.
    EXPECT_EQ(scored, ests[k]) << label << "\nscored: " << scored.dump() << "\nrun: " << ests[k].dump();
    EXPECT_GT(scored.at("samples").get<int>(), 10) << label;
  }
}

TEST_F(External, SensorCsvHasOneRowPerSampleAndTheDocumentedHeader) {
  const std::string text = ReadWholeFile((root_ / "sensors.csv").string());
  EXPECT_EQ(text.substr(0, text.find('\n')), SensorCsvHeader());
  const auto samples = ParseSensorCsv(text, "sensors.csv");
  // tiny_scenario: 0.3 s recorded after settling, sampled at 100 Hz.
  ASSERT_GE(samples.size(), 30u);
  EXPECT_NEAR(samples[1].time - samples[0].time, 0.01, 1e-12);
  EXPECT_TRUE(samples[0].has_joint_accel);
  EXPECT_TRUE(samples[0].has_imu);
  EXPECT_EQ(SensorCsv(samples), text) << "reading and writing again must give the same bytes";
}

class BadEstimate : public External {
 protected:
  // The CoG estimate CSV with line `line` (1 = header) replaced.
  static std::string Edited(std::size_t line, const std::string& with) {
    std::istringstream in(EstimateCsvFromSensorCsv(0));
    std::string out, l;
    for (std::size_t n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
    return out;
  }
};

TEST_F(BadEstimate, MissingColumn) {
  const Result r = Score("t,x\n0,0\n", "missing");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no column 'y'"));
}

TEST_F(BadEstimate, WrongNumberOfRows) {
  const Result r = Score("t,x,y\n0,0,0\n", "short");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 rows, but the case has"));
}

TEST_F(BadEstimate, UnsortedTimes) {
  const std::string csv = EstimateCsvFromSensorCsv(0);
  std::istringstream in(csv);
  std::string header, a, b, rest, l;
  std::getline(in, header), std::getline(in, a), std::getline(in, b);
  while (std::getline(in, l)) rest += l + "\n";
  const Result r = Score(header + "\n" + b + "\n" + a + "\n" + rest, "unsorted");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("line 3: t = "));
  EXPECT_THAT(r.output, HasSubstr("does not increase"));
}

TEST_F(BadEstimate, TimesThatAreNotTheSamples) {
  // Sample 2 moved by a twentieth of a sample period: still increasing, but not its time.
  std::istringstream in(EstimateCsvFromSensorCsv(0));
  std::string l;
  for (int n = 0; n < 4; ++n) std::getline(in, l);
  const double t = std::stod(l.substr(0, l.find(','))) + 0.0005;
  const Result r = Score(Edited(4, fmt::format("{:.17g},0,0,0,1", t)), "mismatched");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("line 4: t = "));
  EXPECT_THAT(r.output, HasSubstr("is not the time of sensor sample 2"));
}

TEST_F(BadEstimate, NaN) {
  std::istringstream in(EstimateCsvFromSensorCsv(0));
  std::string header, first;
  std::getline(in, header), std::getline(in, first);
  const std::string t = first.substr(0, first.find(','));
  const Result r = Score(Edited(2, t + ",nan,0,0,1"), "nan");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("line 2: x: not a finite number"));
}

TEST_F(BadEstimate, FlagOtherThanZeroOrOne) {
  std::istringstream in(EstimateCsvFromSensorCsv(0));
  std::string header, first;
  std::getline(in, header), std::getline(in, first);
  const std::string t = first.substr(0, first.find(','));
  const Result r = Score(Edited(2, t + ",0,0,2,1"), "flag");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("line 2: warning: must be 0 or 1"));
}

TEST_F(BadEstimate, NotARunFolder) {
  const Result r = Sh("sensors " + root_.string() + " --out " + (root_ / "x.csv").string(),
                      root_ / "notrun.log");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("experiment.json: missing (is this a results folder"));
}

}  // namespace
}  // namespace tiplab
