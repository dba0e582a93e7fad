#include "dynamics/cylinder_drive.h"

namespace tiplab {

StrokeSample CommandedStroke(const Scenario& scenario, int i, double t) {
  StrokeSample r = scenario.commands[i]->at(t);
  r.stroke += scenario.initial_stroke[i];
  return r;
}

}  // namespace tiplab
