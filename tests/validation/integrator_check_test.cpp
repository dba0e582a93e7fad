// `tiplab validate integrators`, reduced: one drive, two accuracies, a short run.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "model/model_loader.h"
#include "validation/integrator_check.h"

namespace tiplab {
namespace {

TEST(IntegratorCheck, ReducedRunWritesFilesAndErrorFallsWithAccuracy) {
  const ExcavatorModel m =
      LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
  validation::IntegratorCheckOptions o;
  o.drives = {DriveMode::kServo};
  o.accuracies = {1e-3, 1e-6};
  o.reference_accuracy = 1e-9;
  o.duration = 0.3;
  const auto rows = validation::RunIntegratorCheck(m, o);
  ASSERT_EQ(rows.size(), 1u + 3u * 2u);  // reference + 3 integrators x 2 accuracies
  std::map<IntegratorMethod, std::map<double, double>> err;
  for (const auto& r : rows) {
    ASSERT_TRUE(r.ok) << IntegratorName(r.method) << " " << r.accuracy << ": " << r.failure;
    if (!r.reference) err[r.method][r.accuracy] = r.max_cop_difference;
  }
  for (const auto& [method, e] : err) {
    EXPECT_LT(e.at(1e-6), e.at(1e-3)) << IntegratorName(method);
  }
  const std::string dir = std::string(TIPLAB_BINARY_DIR) + "/test-integrator-check";
  std::filesystem::remove_all(dir);
  const std::string md = validation::WriteIntegratorCheck(rows, o, dir);
  EXPECT_NE(md.find("| servo | cvode | 1e-06 |"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir + "/integrators.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/integrators.md"));
  if (std::filesystem::exists("/usr/bin/python3")) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/work_precision.png"));
  }
}

}  // namespace
}  // namespace tiplab
