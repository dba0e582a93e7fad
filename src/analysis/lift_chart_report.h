// A lift chart as the tables excavator spec sheets print: rated load [kg] per load-point height
// (rows, highest first) and radius (columns), over the front and over the side; "*" marks a
// value limited by the hydraulics (as manufacturers mark it), "-" a point out of reach. The CSV
// is long-form with every quantity per point.
#pragma once

#include <string>

#include "analysis/lift_chart.h"

namespace tiplab {

std::string LiftChartCsv(const LiftChart& chart);
std::string LiftChartMarkdown(const LiftChart& chart);
std::string LiftChartTex(const LiftChart& chart);

}  // namespace tiplab
