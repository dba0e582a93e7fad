// The support rectangle of the tracks, on a hand-built undercarriage.
#include <gtest/gtest.h>

#include "model/support.h"

namespace tiplab {
namespace {

TEST(Support, RectangleSpansBothTracksOuterEdges) {
  ExcavatorModel m;
  m.undercarriage.track_length = 3.0;
  m.undercarriage.gauge = 2.25;
  m.undercarriage.shoe_width = 0.5;
  const SupportRectangle r = SupportOf(m);
  EXPECT_EQ(r.half_length, 1.5);
  EXPECT_EQ(r.half_width, 1.375);  // gauge / 2 + shoe_width / 2
}

}  // namespace
}  // namespace tiplab
