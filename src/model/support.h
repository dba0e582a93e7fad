// The support polygon of the tracks: the rectangle spanned by the two track contact rectangles,
// in U (origin at the centre of the track contact rectangle, on the track bottoms; x forward,
// y left):
//   x in [-track_length/2, +track_length/2],  y in [-w/2, +w/2],  w = gauge + shoe_width.
// The one place it is computed (stability measures, metrics, lift chart, summaries, metadata).
#pragma once

#include "model/excavator_model.h"

namespace tiplab {

struct SupportRectangle {
  double half_length = 0;  // track_length / 2 [m]
  double half_width = 0;   // (gauge + shoe_width) / 2 [m]
};
SupportRectangle SupportOf(const ExcavatorModel& model);

}  // namespace tiplab
