#include "dynamics/scenario.h"

#include <cmath>
#include <sstream>

namespace tiplab {

const char* DriveModeName(DriveMode m) {
  return m.name();
}

const char* IntegratorName(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::kRungeKuttaMerson: return "rk_merson";
    case IntegratorMethod::kCPodes: return "cpodes";
    case IntegratorMethod::kCvode: return "cvode";
  }
  return "?";
}

Scenario ReadScenario(const YamlMap& m, const ExcavatorModel& model) {
  Scenario s;
  s.location = m.location();
  s.name = m.getString("name");
  s.duration = m.getPositive("duration");
  s.settle_time = m.getNonNegative("settle_time");
  s.output_rate = m.getPositive("output_rate");
  s.drive = DriveMode::Named(m.getChoice("drive", DriveNames()));
  {
    const YamlMap im = m.getMap("integrator");
    const std::string method = im.getChoice("method", {"rk_merson", "cpodes", "cvode"});
    s.integrator.method = method == "cpodes"  ? IntegratorMethod::kCPodes
                          : method == "cvode" ? IntegratorMethod::kCvode
                                              : IntegratorMethod::kRungeKuttaMerson;
    s.integrator.accuracy = im.getInRange("accuracy", 1e-12, 1e-1);
    if (im.has("constraint_tolerance")) {
      s.integrator.constraint_tolerance = im.getInRange("constraint_tolerance", 1e-14, 1e-3);
    }
    if (im.has("max_step")) s.integrator.max_step = im.getPositive("max_step");
    if (im.has("min_step")) s.integrator.min_step = im.getPositive("min_step");
    if (im.has("max_steps")) {
      s.integrator.max_steps = static_cast<long>(im.getIntInRange("max_steps", 1, 1000000000));
    }
    if (im.has("project")) {
      s.integrator.project = im.getBool("project");
      if (!s.integrator.project && s.integrator.method != IntegratorMethod::kCvode) {
        im.get("project").fail("project: false needs method: cvode (Simbody's integrators "
                               "always project)");
      }
    }
    im.finish();
  }
  {
    const YamlMap pm = m.getMap("posture");
    const std::vector<double> st = pm.getDoubles("strokes", 3);
    for (int i = 0; i < 3; ++i) {
      const CylinderParams& c = model.cylinders[i];
      if (!(st[i] >= 0 && st[i] <= c.stroke_range())) {
        std::ostringstream os;
        os << CylinderName(static_cast<CylinderId>(i)) << " stroke " << st[i]
           << " m outside its limits [0, " << c.stroke_range() << "] m";
        pm.get("strokes").fail(os.str());
      }
      s.initial_stroke[i] = st[i];
    }
    s.swing_angle = pm.getAngleDeg("swing_deg");
    pm.finish();
  }
  {
    const YamlMap cm = m.getMap("commands");
    const char* names[3] = {"boom", "arm", "bucket"};
    for (int i = 0; i < 3; ++i) s.commands[i] = ReadStrokeCommand(cm.getMap(names[i]));
    cm.finish();
    // The commanded stroke must stay inside the stroke range for the whole run; checked on a
    // 1 ms grid (commands are smooth at that scale).
    const double dt = 1e-3;
    for (int i = 0; i < 3; ++i) {
      const double range = model.cylinders[i].stroke_range();
      for (double t = 0; t <= s.duration + 0.5 * dt; t += dt) {
        const double stroke = s.initial_stroke[i] + s.commands[i]->at(t).stroke;
        if (stroke < 0 || stroke > range) {
          std::ostringstream os;
          os << "the commanded " << names[i] << " stroke reaches " << stroke << " m at t = " << t
             << " s, outside its limits [0, " << range << "] m";
          cm.get(names[i]).fail(os.str());
        }
      }
    }
  }
  {
    const YamlMap sw = m.getMap("swing");
    s.swing_amplitude = sw.getAngleDeg("amplitude_deg");
    s.swing_frequency = sw.getNonNegative("frequency");
    if (s.swing_amplitude != 0 && s.swing_frequency == 0) {
      sw.get("frequency").fail("must be positive when amplitude_deg is not zero");
    }
    sw.finish();
  }
  {
    const YamlMap g = m.getMap("ground");
    s.slope_pitch = g.getAngleDeg("slope_pitch_deg");
    s.slope_roll = g.getAngleDeg("slope_roll_deg");
    if (std::abs(s.slope_pitch) > 0.6 || std::abs(s.slope_roll) > 0.6) {
      g.fail("slopes above 34 deg are outside what the contact model is meant for");
    }
    s.friction = g.getBool("friction");
    s.contact_damping = g.getBool("damping");
    g.finish();
  }
  {
    const YamlMap p = m.getMap("payload");
    s.payload_mass = p.getNonNegative("mass");
    const std::vector<double> c = p.getDoubles("com", 3);
    s.payload_com = Eigen::Vector3d(c[0], c[1], c[2]);
    p.finish();
  }
  if (m.has("gravity")) s.gravity = m.getPositive("gravity");
  if (m.has("stop_tilt_deg")) {
    s.stop_tilt = m.getAngleDeg("stop_tilt_deg");
    if (!(s.stop_tilt > 0 && s.stop_tilt < M_PI / 2)) {
      m.get("stop_tilt_deg").fail("must lie strictly between 0 and 90 deg");
    }
  }
  m.finish();
  return s;
}

Scenario LoadScenarioFile(const std::string& path, const ExcavatorModel& model) {
  const YamlMap top = LoadYamlFile(path).asMap();
  if (top.getChoice("kind", {"scenario"}) != "scenario") top.fail("not a scenario file");
  const Scenario s = ReadScenario(top.getMap("scenario"), model);
  top.finish();
  return s;
}

}  // namespace tiplab
