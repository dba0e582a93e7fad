// Reading back case files: every key the report reads is checked, naming the file and the key.
#include "experiments/case_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Json = nlohmann::ordered_json;

Json GoodCase() {
  const Json axis = {{"rmse", 0.01}, {"max_abs", 0.02}, {"p95", 0.015}, {"bias", 0.0},
                     {"lag", 0.0}, {"jitter", nullptr}};
  return Json{{"index", 3}, {"scenario", "s"}, {"scenario_index", 0}, {"point", "base"},
              {"point_index", 0}, {"seed_index", 3}, {"seed", "12"}, {"truth", "ab"},
              {"condition_index", 0}, {"condition", "default"}, {"condition_axes", Json::object()},
              {"sweep_index", 0},
              {"simulation_ok", true}, {"simulation_failure", ""}, {"tipover_time", -1},
              {"events", {{"front_liftoff", -1}, {"rear_liftoff", 0}, {"edge_loading", -1},
                          {"no_return", -1}, {"no_return_dynamic", -1}, {"tipover", -1}}},
              {"truth_records", 10},
              {"estimators", Json::array({Json{{"label", "cog"}, {"samples", 5}, {"invalid", 0},
                                               {"x", axis}, {"y", axis}, {"margin_rmse", 0.1},
                                               {"edge_samples", 0}, {"edge_beyond", 0},
                                               {"event", false}, {"event_time", -1},
                                               {"episodes", 0}, {"startup_warnings", 0},
                                               {"first_warning", -1}, {"warning_onset", -1},
                                               {"lead_time", 0},
                                               {"missed", false}, {"false_alarms", 0}}})}};
}

class CaseFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tiplab_case_file_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes `text` as case_000003.json and returns the error of reading it ("" if none).
  std::string ErrorOf(const std::string& text, const std::string& name = "case_000003.json") {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    try {
      ReadCaseFile(p, 12);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(CaseFile, AGoodCaseReadsBackWithNullsAsNaN) {
  std::ofstream((dir_ / "case_000003.json").string()) << GoodCase().dump(1);
  const Json j = ReadCaseFile((dir_ / "case_000003.json").string(), 12);
  EXPECT_TRUE(std::isnan(j["estimators"][0]["x"]["jitter"].get<double>()));
}

TEST_F(CaseFile, EveryDamageIsNamed) {
  Json missing = GoodCase();
  missing.erase("simulation_ok");
  EXPECT_THAT(ErrorOf(missing.dump()), HasSubstr("case_000003.json: simulation_ok: missing"));
  Json wrong = GoodCase();
  wrong["estimators"][0]["y"]["p95"] = "high";
  EXPECT_THAT(ErrorOf(wrong.dump()),
              HasSubstr("case_000003.json: estimators[0].y.p95: expected a number (or null), got \"high\""));
  Json negative = GoodCase();
  negative["seed_index"] = -1;
  EXPECT_THAT(ErrorOf(negative.dump()), HasSubstr("seed_index: expected a non-negative integer"));
  EXPECT_THAT(ErrorOf("[]"), HasSubstr("case_000003.json: expected a JSON object, got array"));
  EXPECT_THAT(ErrorOf("{\"index\": "), HasSubstr("case_000003.json: not valid JSON"));
  Json stray = GoodCase();
  stray["index"] = 999999;
  EXPECT_THAT(ErrorOf(stray.dump(), "case_999999.json"),
              HasSubstr("index: case 999999 outside this experiment's cases 0..11"));
  EXPECT_THAT(ErrorOf(GoodCase().dump(), "case_000004.json"),
              HasSubstr("holds case 3, whose file is case_000003.json"));
}

}  // namespace
}  // namespace tiplab
