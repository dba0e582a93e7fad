#include "model/model_checks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>


namespace tiplab {
namespace {

using ::testing::MatchesRegex;

std::string ErrorOf(const ExcavatorModel& m) {
  try {
    ValidateModel(m);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no error";
}

// A small valid model built in code (no file: messages name "hand.yaml" without a line).
// Boom and arm: 3-4-5 cylinder triangles. Bucket four-bar: C3 = (0, 0), E1 = (0, 20),
// D1 = (0, 30), C4 = (9, 18): at the reference pose the rocker C3-E1 and the connecting link
// E1-D1 are in line, a toggle at which the bucket stands still while the rocker turns.
ExcavatorModel HandModel() {
  ExcavatorModel m;
  m.name = "hand";
  m.source_file = "hand.yaml";
  MechanismPins& p = m.pins;
  p.boom_foot = {0, -10};
  p.boom_cylinder_base = {3, -10};
  p.boom_cylinder_rod = {0, -6};
  p.arm_pivot = {0, -1};
  p.arm_cylinder_base = {-3, -1};
  p.arm_cylinder_rod = {0, 3};
  p.rocker_pivot = {0, 0};
  p.bucket_cylinder_base = {10, 5};
  p.rocker_link = {0, 20};
  p.link_bucket = {0, 30};
  p.bucket_pivot = {9, 18};
  p.bucket_tip = {12, 30};
  for (Inertial* b : {&m.undercarriage.inertial, &m.upper_structure, &m.boom, &m.arm, &m.bucket,
                      &m.rocker, &m.link}) {
    b->mass = 1.0;
    b->com.setZero();
    b->inertia_com.setIdentity();
  }
  m.undercarriage.track_length = 4;
  m.undercarriage.shoe_width = 0.5;
  m.undercarriage.gauge = 2;
  m.ground.stiffness = 1e6;  // 17 um static sinkage under the hand model's 7 kg
  m.ground.exponent = 1;
  m.hydraulics.supply_pressure = 2e7;
  m.hydraulics.tank_pressure = 1e5;
  m.hydraulics.relief_pressure = 3e7;
  for (CylinderParams& c : m.cylinders) {
    c.bore = 0.2;
    c.rod_diameter = 0.1;
    c.cushion_length = 0.01;
  }
  // Strokes around the reference lengths 5, 5 and |(10, -15)| = 18.03.
  m.cylinders[0].length_min = m.cylinders[1].length_min = 4.5;
  m.cylinders[0].length_max = m.cylinders[1].length_max = 5.5;
  return m;
}

TEST(ModelChecks, RejectsABucketStrokeThroughTheRockerLinkToggle) {
  ExcavatorModel m = HandModel();
  m.cylinders[2].length_min = 17.5;
  m.cylinders[2].length_max = 18.5;
  EXPECT_THAT(ErrorOf(m),
              MatchesRegex("hand\\.yaml: cylinders\\.bucket\\.length_(min|max): at a bucket "
                           "cylinder length of .* m the rocker and the connecting link are in "
                           "line .*"));
}

}  // namespace
}  // namespace tiplab
