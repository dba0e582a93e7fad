// The experiment runner through the tiplab program: determinism over threads and shards,
// resuming, and its input errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kTiplab = std::string(TIPLAB_BINARY_DIR) + "/tiplab";
const std::string kTiny = std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data/tiny_experiment.yaml";

struct Result {
  int exit_code;
  std::string output;
};

Result Tiplab(const std::string& args) {
  // One log per test process (ctest runs tests in parallel).
  const std::string log =
      fs::temp_directory_path() / ("tiplab_runner_test_" + std::to_string(getpid()) + ".log");
  const int rc = std::system((kTiplab + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(rc), ss.str()};
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every result file of two folders, byte for byte (provenance excepted: it names the binary's
// revision, not a result).
void ExpectSameResults(const fs::path& a, const fs::path& b) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel == "provenance.json") continue;
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    EXPECT_EQ(Slurp(e.path()), Slurp(b / rel)) << rel;
    ++n;
  }
  EXPECT_GT(n, 20u);  // cases, series, truths and tables were compared
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id too: test runs of other build trees may run at the same time.
    root_ = fs::temp_directory_path() /
            ("tiplab_runner_" + std::to_string(getpid()) + "_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string dir(const std::string& name) const { return (root_ / name).string(); }
  fs::path root_;
};

TEST_F(RunnerTest, OneAndTwoThreadsGiveTheSameBytes) {
  const Result r1 = Tiplab("run " + kTiny + " --out " + dir("t1") + " --threads 1 --no-plots");
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const Result r2 = Tiplab("run " + kTiny + " --out " + dir("t2") + " --threads 2 --no-plots");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  ExpectSameResults(dir("t1"), dir("t2"));
}

TEST_F(RunnerTest, ShardsMergeToTheSingleRun) {
  ASSERT_EQ(Tiplab("run " + kTiny + " --out " + dir("one") + " --threads 2 --no-plots").exit_code, 0);
  for (int i = 0; i < 3; ++i) {
    const Result r = Tiplab("run " + kTiny + " --out " + dir("s" + std::to_string(i)) + " --shard " +
                         std::to_string(i) + "/3 --threads 1 --no-plots");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("4 cases in this shard"));
  }
  const Result m = Tiplab("merge " + dir("s0") + " " + dir("s1") + " " + dir("s2") + " --out " +
                       dir("merged") + " --no-plots");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  ExpectSameResults(dir("one"), dir("merged"));
}

TEST_F(RunnerTest, AKilledRunResumesAndEndsIdentical) {
  ASSERT_EQ(Tiplab("run " + kTiny + " --out " + dir("full") + " --no-plots").exit_code, 0);
  ASSERT_EQ(Tiplab("run " + kTiny + " --out " + dir("cut") + " --no-plots").exit_code, 0);
  // As if killed: two finished cases lost, one half-written file left behind.
  fs::remove(dir("cut") + "/cases/case_000003.json");
  fs::remove(dir("cut") + "/cases/case_000010.json");
  std::ofstream(dir("cut") + "/cases/case_000003.json.tmp") << "{\"trunc";
  const Result r = Tiplab("run " + kTiny + " --out " + dir("cut") + " --no-plots");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("10 resumed from disk, 2 run"));
  fs::remove(dir("cut") + "/cases/case_000003.json.tmp");
  ExpectSameResults(dir("full"), dir("cut"));
}

TEST_F(RunnerTest, RefusesAFolderOfAnotherExperiment) {
  ASSERT_EQ(Tiplab("run " + kTiny + " --out " + dir("r") + " --no-plots").exit_code, 0);
  const std::string other = dir("other.yaml");
  std::string text = Slurp(kTiny);
  text.replace(text.find("name: tiny"), 10, "name: tiny2");
  text.replace(text.find("model: ../../../"), 16, "model: " + std::string(TIPLAB_SOURCE_DIR) + "/");
  text.replace(text.find("file: tiny_scenario.yaml"), 24,
               "file: " + std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data/tiny_scenario.yaml");
  std::ofstream(other) << text;
  const std::string before = Slurp(dir("r") + "/summary.csv");
  const Result r = Tiplab("run " + other + " --out " + dir("r") + " --no-plots");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("holds the results of another experiment ('tiny'"));
  EXPECT_EQ(Slurp(dir("r") + "/summary.csv"), before);  // nothing overwritten
}

// Writes a variant of the tiny experiment with one replacement and returns its path.
std::string Variant(const fs::path& root, const std::string& from, const std::string& to) {
  std::string text = Slurp(kTiny);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  text.replace(text.find("model: ../../../"), 16, "model: " + std::string(TIPLAB_SOURCE_DIR) + "/");
  text.replace(text.find("file: tiny_scenario.yaml"), 24,
               "file: " + std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data/tiny_scenario.yaml");
  const fs::path p = root / "variant.yaml";
  std::ofstream(p) << text;
  return p.string();
}

TEST_F(RunnerTest, InputErrorsAreClearAndExitTwo) {
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"{name: cog}", "{name: cgo}", "unknown estimator 'cgo' (known: cog"},
      {"values: [0.5, 2.0]", "values: []", "a sweep axis needs at least one value"},
      {"mode: product", "mode: product\n  max_cases: 5", "more than max_cases = 5"},
      {"path: sensors.joint_accel_noise", "path: sensors.joint_acel_noise",
       "sweep path: 'joint_acel_noise' does not exist"},
      {"path: sensors.joint_accel_noise", "path: weather.rain", "must start with one of"},
      {"seeds: {base: 7, count: 3}", "seeds: {base: 7, count: 3, colour: red}", "seeds.colour: unknown key"},
      {"sample_rate: 100", "sample_rate: 300", "does not divide the ground truth's output rate"},
  };
  for (const Case& c : cases) {
    const std::string file = Variant(root_, c.from, c.to);
    const Result check = Tiplab("check " + file);
    EXPECT_EQ(check.exit_code, 2) << c.to << "\n" << check.output;
    EXPECT_THAT(check.output, HasSubstr(c.message)) << c.to;
    const Result run = Tiplab("run " + file + " --out " + dir("never") + " --no-plots");
    EXPECT_EQ(run.exit_code, 2) << c.to;
    EXPECT_FALSE(fs::exists(dir("never") + "/cases")) << c.to;  // nothing was started
  }
  const Result shard = Tiplab("run " + kTiny + " --out " + dir("x") + " --shard 3/3 --no-plots");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_THAT(shard.output, HasSubstr("shard 3/3 out of range"));
  const Result bad = Tiplab("run " + kTiny + " --out " + dir("x") + " --shard two --no-plots");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("expected I/N"));
}

}  // namespace
}  // namespace tiplab
