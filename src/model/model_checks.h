// Physical validity of a loaded model: checks that no single key can make, such as the
// mechanism closing over every cylinder's stroke. Each failure names the responsible key.
#pragma once

#include "model/excavator_model.h"

namespace tiplab {

// Throws InputError naming the file, line and key of the first violated condition.
void ValidateModel(const ExcavatorModel& model);
// Mean pressure of the machine's weight (standard gravity) on its two track rectangles [Pa].
double MeanGroundPressure(const ExcavatorModel& model);

}  // namespace tiplab
