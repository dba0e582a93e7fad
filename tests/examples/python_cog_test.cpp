// examples/python_cog (issue 16 item 3): the CoG estimator written in Python from the documents,
// fed the sensor CSV and the estimator-model JSON of `tiplab sensors --case all --model-json`,
// scored into the run with `tiplab score --case all --add`, gets the built-in CoG's metrics in
// every case; and `--add` itself: it re-renders the tables and claims, replaces its own earlier scores and
// refuses the run's labels and a pattern without {case}.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/files.h"
#include "model/model_loader.h"
#include "model/support.h"

#include "../common/run_tiplab.h"

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::json;

const std::string kSource = TIPLAB_SOURCE_DIR;
const std::string kExperiment = kSource + "/tests/experiments/data/external_two_seeds.yaml";
const std::string kScript = kSource + "/examples/python_cog/cog_estimator.py";
constexpr int kCases = 2;

bool HavePythonWithNumpy() {
  return std::system("/usr/bin/python3 -c 'import numpy' > /dev/null 2>&1") == 0;
}

class PythonCog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("tiplab_python_cog_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const auto r = Sh("run " + kExperiment + " --out " + Run() + " --threads 1 --quiet --no-plots");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto s = Sh("sensors " + Run() + " --case all --out " + Path("sensors_{case}.csv") +
                      " --model-json " + Path("model.json"));
    ASSERT_EQ(s.exit_code, 0) << s.output;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static testing::TiplabResult Sh(const std::string& args) {
    return testing::RunTiplab(args, (root_ / "log.txt").string());
  }
  static std::string Run() { return (root_ / "run").string(); }
  static std::string Path(const std::string& name) { return (root_ / name).string(); }
  static Json CaseFile(int i) {
    std::ifstream in(Run() + "/cases/case_00000" + std::to_string(i) + ".json");
    return Json::parse(in);
  }
  static const Json& Entry(const Json& c, const std::string& label) {
    for (const Json& e : c.at("estimators")) {
      if (e.at("label") == label) return e;
    }
    static const Json none;
    return none;
  }
  // Runs the example on every case's sensor CSV.
  static void RunExample() {
    for (int i = 0; i < kCases; ++i) {
      const std::string cmd = "/usr/bin/python3 " + kScript + " " +
                              Path("sensors_" + std::to_string(i) + ".csv") + " " +
                              Path("model.json") + " " + Path("pycog_" + std::to_string(i) + ".csv") +
                              " > " + Path("python.log") + " 2>&1";
      ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadWholeFile(Path("python.log"));
    }
  }

  static fs::path root_;
};
fs::path PythonCog::root_;

TEST_F(PythonCog, ModelJsonHoldsTheEstimatorModel) {
  std::ifstream in(Path("model.json"));
  const Json j = Json::parse(in);
  const ExcavatorModel m = LoadModel(Run() + "/estimator_model.yaml");
  EXPECT_EQ(j.at("tiplab_estimator_model"), 1);
  double mass = 0;
  for (const auto& [name, body] : j.at("bodies").items()) mass += body.at("mass").get<double>();
  EXPECT_NEAR(mass, m.totalMass(), 1e-12 * m.totalMass()) << "seven bodies, the model's mass";
  EXPECT_EQ(j.at("support").at("half_length").get<double>(), SupportOf(m).half_length);
  EXPECT_EQ(j.at("support").at("half_width").get<double>(), SupportOf(m).half_width);
  EXPECT_EQ(j.at("pins").at("bucket_pivot")[0].get<double>(), m.pins.bucket_pivot.x());
  EXPECT_EQ(j.at("pins").at("bucket_pivot")[1].get<double>(), m.pins.bucket_pivot.y());
  EXPECT_EQ(j.at("cylinders").at("arm").at("length_min").get<double>(),
            m.cylinders[1].length_min);
}

TEST_F(PythonCog, ScoredIntoTheRunItGetsTheBuiltInCogsMetrics) {
  if (!HavePythonWithNumpy()) GTEST_SKIP() << "/usr/bin/python3 with numpy not installed";
  RunExample();
  const auto r = Sh("score " + Run() + " " + Path("pycog_{case}.csv") +
                    " --label pycog --case all --add --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 0; i < kCases; ++i) {
    const Json c = CaseFile(i);
    ASSERT_EQ(c.at("estimators").size(), 3u) << "cog, sczmp and the added pycog";
    Json cog = Entry(c, "cog"), py = Entry(c, "pycog");
    ASSERT_FALSE(py.is_null());
    EXPECT_GT(py.at("samples").get<int>(), 10);
    // The example repeats the built-in's arithmetic in its order with the same libm and the CSVs
    // carry 17 digits, so the numbers agree to rounding: 1e-12 m is 1e-10 of the 10 mm errors.
    for (const auto& [key, value] : cog.items()) {
      if (key == "label") continue;
      const std::function<void(const Json&, const Json&, const std::string&)> same =
          [&](const Json& a, const Json& b, const std::string& path) {
            if (a.is_object()) {
              for (const auto& [k, v] : a.items()) same(v, b.at(k), path + "." + k);
            } else if (a.is_number_float() && std::isfinite(a.get<double>())) {
              EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-12) << "case " << i << " " << path;
            } else {
              EXPECT_EQ(a, b) << "case " << i << " " << path;
            }
          };
      same(value, py.at(key), key);
    }
  }
  const std::string summary = ReadWholeFile(Run() + "/summary.md");
  EXPECT_THAT(summary, HasSubstr("| tiny | base | pycog | 2 |")) << summary;
  EXPECT_THAT(ReadWholeFile(Run() + "/metrics.csv"), HasSubstr(",pycog,ok,"));
  // The experiment has a train set: the comparison claims judge the added estimator too.
  EXPECT_THAT(ReadWholeFile(Run() + "/claims.md"), HasSubstr("`pycog` is more accurate than SCZMP"));

  // Scoring again replaces the earlier scores instead of adding a second entry.
  const auto again = Sh("score " + Run() + " " + Path("pycog_{case}.csv") +
                        " --label pycog --case 1 --add --no-plots");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(CaseFile(1).at("estimators").size(), 3u);
}

TEST_F(PythonCog, AddRefusesTheRunsOwnLabel) {
  if (!HavePythonWithNumpy()) GTEST_SKIP() << "/usr/bin/python3 with numpy not installed";
  RunExample();
  const Json before = CaseFile(0);
  const auto r = Sh("score " + Run() + " " + Path("pycog_0.csv") + " --label cog --add --no-plots");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("'cog' is an estimator of the run"));
  EXPECT_EQ(CaseFile(0), before) << "a refused --add leaves the case file as it was";
}

TEST_F(PythonCog, CaseAllNeedsACasePattern) {
  const auto r = Sh("sensors " + Run() + " --case all --out " + Path("one.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("must contain {case}"));
  const auto s = Sh("score " + Run() + " " + Path("one.csv") + " --label x --case all");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_THAT(s.output, HasSubstr("must contain {case}"));
  const auto bad = Sh("sensors " + Run() + " --case 1x --out " + Path("one.csv"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("expected a case index or 'all'"));
}

}  // namespace
}  // namespace tiplab
