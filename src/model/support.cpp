#include "model/support.h"

namespace tiplab {

SupportRectangle SupportOf(const ExcavatorModel& model) {
  const Undercarriage& u = model.undercarriage;
  return SupportRectangle{0.5 * u.track_length, 0.5 * (u.gauge + u.shoe_width)};
}

}  // namespace tiplab
