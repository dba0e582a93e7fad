// The lift-chart verification table: static against simulated tipping load per checked point.
#pragma once

#include <string>
#include <vector>

#include "analysis/lift_verification.h"

namespace tiplab {

// Up to three reachable points per direction whose load can tip the machine (the chart's
// smallest, middle and largest radius among them), for VerifyTippingLoad.
struct LiftCheckPoint {
  double radius = 0, height = 0;
  LiftDirection direction = LiftDirection::kFront;
};
std::vector<LiftCheckPoint> ChooseVerificationPoints(const LiftChart& chart);

std::string LiftVerificationCsv(const std::vector<LiftVerification>& v);
std::string LiftVerificationMarkdown(const std::string& model_name, const std::string& ground,
                                     const std::vector<LiftVerification>& v,
                                     const LiftVerificationOptions& o);

}  // namespace tiplab
