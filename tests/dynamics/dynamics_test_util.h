// Shared helpers of the dynamics tests: bundled models and scenarios written inline.
#pragma once

#include <sstream>
#include <string>

#include "common/yaml_reader.h"
#include "dynamics/scenario.h"
#include "model/model_loader.h"

namespace tiplab::testing {

inline std::string Num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

inline ExcavatorModel BundledModel(const std::string& name) {
  return LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/" + name + ".yaml");
}

// A scenario with every cylinder holding still, unless `commands` replaces the command block.
inline std::string ScenarioText(const std::string& drive, const std::string& strokes,
                                double duration, double settle, double rate, double accuracy,
                                const std::string& commands = "",
                                const std::string& ground = "friction: true, damping: true",
                                const std::string& swing = "amplitude_deg: 0, frequency: 0") {
  const std::string hold = "    boom: {type: hold}\n    arm: {type: hold}\n    bucket: {type: hold}\n";
  return "name: test\nduration: " + Num(duration) +
         "\nsettle_time: " + Num(settle) + "\noutput_rate: " + Num(rate) +
         "\ndrive: " + drive + "\nintegrator: {method: rk_merson, accuracy: " +
         Num(accuracy) + "}\nposture: {strokes: " + strokes +
         ", swing_deg: 0}\ncommands:\n" + (commands.empty() ? hold : commands) +
         "swing: {" + swing + "}\nground: {slope_pitch_deg: 0, slope_roll_deg: 0, " + ground +
         "}\npayload: {mass: 0, com: [0, 0, 0]}\n";
}

inline Scenario ParseScenario(const std::string& text, const ExcavatorModel& m) {
  return ReadScenario(ParseYamlString(text, "scenario.yaml").asMap(), m);
}

}  // namespace tiplab::testing
