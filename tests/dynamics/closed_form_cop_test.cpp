// The ground truth of a paper case with the closed-form bucket linkage against the constraint
// version: the paper's Table 3 inputs, kinematic drive (the closed form needs a drive that
// prescribes the rocker), RK-Merson at 1e-8 so that the integration error (0.09-0.2 mm at the
// bundled 1e-6 on the rigid floor, docs/performance.md) is far below the bound. About 2 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dynamics/simulate.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

ExcavatorModel PaperModel(bool closed_form) {
  std::ifstream in(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  if (closed_form) {
    const std::string key = "\nmechanism:\n";
    t.insert(t.find(key) + key.size(), "  bucket_linkage: closed_form\n");
  }
  return ParseModel(t, "paper_scale.yaml");
}

SimulationResult RunTable3(const ExcavatorModel& m) {
  Scenario sc = LoadScenarioFile(
      std::string(TIPLAB_SOURCE_DIR) + "/experiments/scenarios/paper_table3_stable.yaml", m);
  sc.drive = DriveMode::kKinematic;
  sc.duration = 1.5;  // the hydraulic case tips at 2.06 s; the first 1.5 s carry the motion
  sc.integrator.accuracy = 1e-8;
  const ExcavatorSystem sys(m, sc);
  return Simulate(sys);
}

TEST(ClosedFormLinkageCop, PaperTable3CopMatchesTheConstraintVersion) {
  const SimulationResult a = RunTable3(PaperModel(false));
  const SimulationResult b = RunTable3(PaperModel(true));
  ASSERT_TRUE(a.ok) << a.failure;
  ASSERT_TRUE(b.ok) << b.failure;
  ASSERT_EQ(a.records.size(), b.records.size());
  double worst = 0;
  for (size_t k = 0; k < a.records.size(); ++k) {
    // The CoP in U's (x, y) (cop_U; the plane CoP differs from it by U's pose, which the two
    // runs integrate alike).
    worst = std::max(worst, (a.records[k].cop_U - b.records[k].cop_U).norm());
  }
  // 0.1 mm: the bound (measured 0.0008 mm). The two runs integrate different equations
  // of the same mechanism, so they differ by the integration error of each; a lost inertia
  // term (e.g. the link's) would move the CoP by the link's share of the dynamic moment.
  EXPECT_LT(worst, 1e-4);
  RecordProperty("max_cop_difference_m", std::to_string(worst));
}

}  // namespace
}  // namespace tiplab
