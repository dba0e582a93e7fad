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

// Runs tiplab; a failure carries its exit code and output (a flaky run then says why).
::testing::AssertionResult Runs(const std::string& args) {
  const Result r = Tiplab(args);
  if (r.exit_code == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "tiplab " << args << " exited " << r.exit_code << ":\n"
                                       << r.output;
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
    // The process id too: other checkouts on the same machine run the same tests at once.
    root_ = fs::temp_directory_path() /
            ("tiplab_runner_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string dir(const std::string& name) const { return (root_ / name).string(); }
  fs::path root_;
};

TEST_F(RunnerTest, OneAndTwoThreadsGiveTheSameBytes) {
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("t1") + " --threads 1 --no-plots"));
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("t2") + " --threads 2 --no-plots"));
  ExpectSameResults(dir("t1"), dir("t2"));
}

TEST_F(RunnerTest, ShardsMergeToTheSingleRun) {
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("one") + " --threads 2 --no-plots"));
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
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("full") + " --no-plots"));
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("cut") + " --no-plots"));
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
  ASSERT_TRUE(Runs("run " + kTiny + " --out " + dir("r") + " --no-plots"));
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

// A condition matrix of one axis, two grounds.
const std::string kTwoGrounds =
    "conditions:\n"
    "  axes:\n"
    "    - name: ground\n"
    "      values:\n"
    "        - {label: a, set: {model.ground: {type: elastic, stiffness: 1.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}\n"
    "        - {label: b, set: {model.ground: {type: elastic, stiffness: 2.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}\n";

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
      {"event: no_return", "event: cop_margin",
       "variant.yaml:23:18: metrics.event: unknown value 'cop_margin' (expected one of: "
       "front_liftoff, rear_liftoff, edge_loading, no_return, no_return_dynamic, tipover)"},
      {"warning_horizon: 1.0", "warning_horizon: -1.0",
       "variant.yaml:23:46: metrics.warning_horizon: must be positive, got -1.0"},
      {"sweep:", kTwoGrounds + "  max_cases: 20\nsweep:",
       "variant.yaml:27:3: conditions: the condition matrix has more than max_cases = 20 cases "
       "(2 conditions x 12 cases each)"},
      {"sweep:", kTwoGrounds + "        - {label: b, set: {model.ground: {type: elastic, stiffness: 3.0e8, exponent: 1.0, damping: 20.0, friction: {model: bristle, coefficient: 0.6, stiction_length: 1.0e-4, damping_time: 0.005}}}}\nsweep:",
       "conditions.axes[0].values[2]: condition value 'b' used twice on axis 'ground'"},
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

// experiment.json names the experiment file the same way however the path was typed (relative
// from two working directories, absolute, with `..`): relative to the checkout that holds it.
// A shard with no cases (12 cases, shard 999/1000) writes experiment.json and simulates nothing.
TEST_F(RunnerTest, ExperimentJsonDoesNotDependOnHowThePathIsTyped) {
  const fs::path cwd = fs::current_path();
  const auto idFile = [&](const fs::path& from, const std::string& typed, const std::string& out) {
    fs::current_path(from);
    const Result r = Tiplab("run " + typed + " --out " + dir(out) + " --shard 999/1000 --quiet");
    fs::current_path(cwd);
    EXPECT_EQ(r.exit_code, 0) << typed << "\n" << r.output;
    return Slurp(dir(out) + "/experiment.json");
  };
  const fs::path src = TIPLAB_SOURCE_DIR;
  const std::string rel = idFile(src, "tests/experiments/data/tiny_experiment.yaml", "rel");
  EXPECT_EQ(idFile(src / "tests", "experiments/data/tiny_experiment.yaml", "rel2"), rel);
  EXPECT_EQ(idFile(root_, kTiny, "abs"), rel);
  EXPECT_EQ(idFile(root_, src.string() + "/tests/../tests/experiments/data/tiny_experiment.yaml", "dots"), rel);
  if (fs::exists(src / ".git")) {
    EXPECT_THAT(rel, HasSubstr("\"experiment_file\": \"tests/experiments/data/tiny_experiment.yaml\""));
  }
  // Outside any checkout: the absolute path, symlinks resolved.
  const std::string copy = Variant(root_, "name: tiny", "name: tiny");
  EXPECT_THAT(idFile(root_, "variant.yaml", "outside"),
              HasSubstr("\"experiment_file\": \"" + fs::canonical(copy).generic_string() + "\""));
}

// Conditions multiply the sweep points (condition major); each case names its condition, the
// overrides reach the truth model, and the summary has a row per condition and sweep point.
TEST_F(RunnerTest, ConditionMatrixCrossesTheSweepPoints) {
  std::string text = Slurp(Variant(root_, "sweep:", kTwoGrounds + "sweep:"));
  text.replace(text.find("count: 3"), 8, "count: 1");
  text.replace(text.find("values: [0.5, 2.0]"), 18, "values: [2.0]");
  const fs::path file = root_ / "conditions.yaml";
  std::ofstream(file) << text;
  ASSERT_TRUE(Runs("run " + file.string() + " --out " + dir("c") + " --no-plots --quiet"));
  // 1 scenario x (2 conditions x 2 sweep points) x 1 seed = 4 cases, 4 ground truths.
  const std::string c0 = Slurp(dir("c") + "/cases/case_000000.json");
  const std::string c3 = Slurp(dir("c") + "/cases/case_000003.json");
  EXPECT_FALSE(fs::exists(dir("c") + "/cases/case_000004.json"));
  EXPECT_THAT(c0, HasSubstr("\"condition\": \"ground=a\""));
  EXPECT_THAT(c0, HasSubstr("\"sweep_index\": 0"));
  EXPECT_THAT(c3, HasSubstr("\"condition\": \"ground=b\""));
  EXPECT_THAT(c3, HasSubstr("\"point\": \"ground=b | scenario.commands.boom.amplitude=0.08, "
                            "sensors.joint_accel_noise=2.0\""));
  EXPECT_THAT(c3, HasSubstr("\"events\": {"));
  std::size_t truths = 0;
  for (const auto& e : fs::directory_iterator(dir("c") + "/truth")) truths += e.is_regular_file();
  EXPECT_EQ(truths, 4u);
  EXPECT_THAT(Slurp(dir("c") + "/summary.md"),
              // A '|' inside a cell is escaped: unescaped it would split the Markdown table.
              HasSubstr("| ground=b \\| scenario.commands.boom.amplitude=0.08, "
                        "sensors.joint_accel_noise=2.0 | cog |"));
}

}  // namespace
}  // namespace tiplab
