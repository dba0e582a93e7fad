#include "experiments/estimator_model_json.h"

#include "model/support.h"

namespace tiplab {
namespace {

using Json = nlohmann::ordered_json;

Json Point(const PlanePoint& p) { return Json::array({p.x(), p.y()}); }

Json Body(const Inertial& b) {
  Json inertia = Json::array();
  for (int r = 0; r < 3; ++r) {
    inertia.push_back(Json::array({b.inertia_com(r, 0), b.inertia_com(r, 1), b.inertia_com(r, 2)}));
  }
  return Json{{"mass", b.mass},
              {"com", Json::array({b.com.x(), b.com.y(), b.com.z()})},
              {"inertia_com", inertia}};
}

}  // namespace

Json EstimatorModelJson(const ExcavatorModel& m) {
  const MechanismPins& p = m.pins;
  Json pins{{"boom_foot", Point(p.boom_foot)},
            {"boom_cylinder_base", Point(p.boom_cylinder_base)},
            {"boom_cylinder_rod", Point(p.boom_cylinder_rod)},
            {"arm_cylinder_base", Point(p.arm_cylinder_base)},
            {"arm_pivot", Point(p.arm_pivot)},
            {"arm_cylinder_rod", Point(p.arm_cylinder_rod)},
            {"bucket_cylinder_base", Point(p.bucket_cylinder_base)},
            {"rocker_pivot", Point(p.rocker_pivot)},
            {"bucket_pivot", Point(p.bucket_pivot)},
            {"rocker_link", Point(p.rocker_link)},
            {"link_bucket", Point(p.link_bucket)},
            {"bucket_tip", Point(p.bucket_tip)}};
  Json cylinders = Json::object();
  for (int i = 0; i < kNumCylinders; ++i) {
    const CylinderParams& c = m.cylinders[i];
    cylinders[CylinderName(static_cast<CylinderId>(i))] =
        Json{{"length_min", c.length_min},      {"length_max", c.length_max},
             {"area_cap", c.area_cap()},        {"area_rod", c.area_rod()},
             {"max_acceleration", c.max_acceleration}};
  }
  const SupportRectangle s = SupportOf(m);
  return Json{
      {"tiplab_estimator_model", kEstimatorModelJsonVersion},
      {"name", m.name},
      {"units", "SI (m, kg, kg m^2, m^2, m/s^2)"},
      {"pins", pins},
      {"mechanism_y", m.mechanism_y},
      {"swing", Json{{"axis_x", m.swing.axis_x}, {"bearing_height", m.swing.bearing_height}}},
      {"bodies", Json{{"undercarriage", Body(m.undercarriage.inertial)},
                      {"upper_structure", Body(m.upper_structure)},
                      {"boom", Body(m.boom)},
                      {"arm", Body(m.arm)},
                      {"bucket", Body(m.bucket)},
                      {"rocker", Body(m.rocker)},
                      {"link", Body(m.link)}}},
      {"cylinders", cylinders},
      {"support", Json{{"half_length", s.half_length}, {"half_width", s.half_width}}}};
}

}  // namespace tiplab
