// A file that breaks the layering three ways (tests/layering: the check must fail on it).
#include <Simbody.h>
#include "dynamics/simulate.h"
#include "sensors/noise.h"
#include "kinematics/excavator_kinematics.h"
