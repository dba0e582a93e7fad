// The files of the Andrews validation study: one CSV per run with 1 + 14 columns and a row per
// output time, and a JSON summary carrying the agreement and the cost.
#include "validation/andrews_report.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace tiplab::validation {
namespace {

TEST(AndrewsReportTest, WritesSeriesAndSummary) {
  AndrewsValidationOptions options;
  options.accuracies = {1e-6};
  options.output_intervals = 5;
  options.run_cpodes = false;
  const AndrewsValidationResult result = RunAndrewsValidation(AndrewsParameters{}, options);
  const std::filesystem::path dir =
      std::filesystem::path(TIPLAB_BINARY_DIR) / "test-output" / "andrews_report_test";
  std::filesystem::remove_all(dir);
  const std::string md = WriteAndrewsReport(result, dir);
  EXPECT_NE(md.find("simbody-rk-merson vs ida-ggl-index2"), std::string::npos);

  std::ifstream csv(dir / "andrews_simbody-rk-merson_1e-06.csv");
  ASSERT_TRUE(csv) << "missing CSV";
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,q_beta,", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, options.output_intervals + 1);

  std::ifstream json_file(dir / "andrews_summary.json");
  ASSERT_TRUE(json_file) << "missing JSON";
  const nlohmann::json json = nlohmann::json::parse(json_file);
  const nlohmann::json& runs = json.at("cases").at(0).at("runs");
  // RK-Merson, Simbody model by CVODE, equations by CVODE, IDA index-1, IDA GGL
  ASSERT_EQ(runs.size(), 5u);
  for (const nlohmann::json& run : runs) {
    EXPECT_GT(run.at("steps").get<long>(), 0) << run.at("method");
    EXPECT_LT(run.at("vs_reference").at("angle_rel").get<double>(), 1e-3) << run.at("method");
  }
  EXPECT_EQ(json.at("cases").at(0).at("agreement").size(), 4u);  // each against IDA GGL
}

}  // namespace
}  // namespace tiplab::validation
