#include "dynamics/scenario_loads.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/files.h"
#include "common/physical_bounds.h"

namespace tiplab {
namespace {

// The largest force of any load [N]: the weight of kMaxBodyMass at 3 g.
constexpr double kMaxForce = kMaxBodyMass * 30.0;

Eigen::Vector3d ReadPoint(const YamlMap& m, const std::string& key) {
  const std::vector<double> c = m.getDoubles(key, 3);
  const Eigen::Vector3d p(c[0], c[1], c[2]);
  if (!(p.cwiseAbs().maxCoeff() <= kMaxGeometry)) {
    std::ostringstream os;
    os << "coordinate " << p.cwiseAbs().maxCoeff() << " m beyond " << kMaxGeometry << " m";
    m.get(key).fail(os.str());
  }
  return p;
}

double ReadBounded(const YamlMap& m, const std::string& key, double hi, const char* unit) {
  const double v = m.getNonNegative(key);
  if (v > hi) {
    std::ostringstream os;
    os << v << " " << unit << " above " << hi << " " << unit;
    m.get(key).fail(os.str());
  }
  return v;
}

BodyIndex ReadBody(const YamlMap& m) {
  const std::vector<std::string> names = {"undercarriage", "upper", "boom", "arm",
                                          "bucket", "rocker", "link"};
  const std::string b = m.getChoice("body", names);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == b) return static_cast<BodyIndex>(i);
  }
  return BodyIndex::kArm;
}

void ReadPointLoads(const YamlSeq& seq, std::vector<PointLoad>* out) {
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const YamlMap m = seq.at(i).asMap();
    PointLoad l;
    l.body = ReadBody(m);
    l.point_S = ReadPoint(m, "point");
    l.initial = ReadBounded(m, "initial", kMaxForce, "N");
    l.rate = ReadBounded(m, "rate", kMaxForce, "N/s");
    m.finish();
    out->push_back(l);
  }
}

PayloadSchedule ReadPayloadSchedule(const YamlMap& m) {
  PayloadSchedule p;
  p.transition = m.getPositive("transition");
  if (p.transition > 600.0) m.get("transition").fail("above 600 s");
  const YamlSeq steps = m.getSeq("steps");
  if (steps.size() == 0) steps.fail("at least one step {t, mass, com}");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const YamlMap sm = steps.at(i).asMap();
    PayloadStep s;
    s.t = sm.getDouble("t");
    if (!(s.t >= 0)) sm.get("t").fail("must be >= 0 (the recorded run starts at t = 0)");
    s.mass = ReadBounded(sm, "mass", kMaxBodyMass, "kg");
    s.com_S = ReadPoint(sm, "com");
    if (!p.steps.empty()) {
      const double prev = p.steps.back().t;
      if (!(s.t > prev)) {
        std::ostringstream os;
        os << "times out of order: " << s.t << " s after " << prev << " s";
        sm.get("t").fail(os.str());
      }
      if (s.t - prev < p.transition) {
        std::ostringstream os;
        os << "only " << s.t - prev << " s after the previous step, less than transition "
           << p.transition << " s (the changes would overlap)";
        sm.get("t").fail(os.str());
      }
    }
    sm.finish();
    p.steps.push_back(s);
  }
  m.finish();
  return p;
}

DiggingLaw ReadDiggingLaw(const YamlMap& m) {
  DiggingLaw d;
  d.width = m.getPositive("width");
  if (d.width > kMaxGeometry) m.get("width").fail("beyond 1000 m");
  d.unit_weight = ReadBounded(m, "unit_weight", 1e6, "N/m^3");
  d.cohesion = ReadBounded(m, "cohesion", 1e9, "Pa");
  d.n_gamma = ReadBounded(m, "n_gamma", 1e3, "(-)");
  d.n_c = ReadBounded(m, "n_c", 1e3, "(-)");
  d.normal_ratio = ReadBounded(m, "normal_ratio", 10.0, "(-)");
  d.soil_metal_friction = ReadBounded(m, "soil_metal_friction", 10.0, "(-)");
  d.transition_velocity = m.getPositive("transition_velocity");
  if (d.unit_weight * d.n_gamma == 0 && d.cohesion * d.n_c == 0) {
    m.fail("no cutting resistance: unit_weight x n_gamma and cohesion x n_c are both zero");
  }
  m.finish();
  return d;
}

BucketGroundContact ReadBucketGround(const YamlMap& m) {
  BucketGroundContact c;
  c.stiffness = m.getPositive("stiffness");
  if (c.stiffness > 1e13) m.get("stiffness").fail("above 1e13 N/m");
  c.damping = ReadBounded(m, "damping", 1e4, "s/m");
  c.friction = ReadBounded(m, "friction", 10.0, "(-)");
  c.transition_velocity = m.getPositive("transition_velocity");
  m.finish();
  return c;
}

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool ParseFinite(const std::string& field, double* out) {
  const std::string text = Trim(field);
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(*out);
}

}  // namespace

TipForceSeries ParseTipForceCsv(const std::string& text, const std::string& path) {
  TipForceSeries s;
  std::istringstream lines(text);
  std::string line;
  int line_no = 0;
  // Column of t, fx, fy, fz in a row (-1: absent); found from the header.
  int col[4] = {-1, -1, -1, -1};
  const char* names[4] = {"t", "fx", "fy", "fz"};
  std::size_t columns = 0;
  while (std::getline(lines, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty() || Trim(line)[0] == '#') continue;
    // Split on commas, keeping each field's 1-based column.
    std::vector<std::string> fields;
    std::vector<int> starts;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      fields.push_back(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
      starts.push_back(static_cast<int>(from) + 1);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (columns == 0) {  // the header
      for (std::size_t i = 0; i < fields.size(); ++i) {
        std::string name = Trim(fields[i]);
        for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        int k = -1;
        for (int j = 0; j < 4; ++j) {
          if (name == names[j]) k = j;
        }
        if (k < 0) {
          throw InputError(SourceLocation{path, line_no, starts[i]}, Trim(fields[i]),
                           "unknown column (expected t, fx, fz and optionally fy)");
        }
        if (col[k] >= 0) {
          throw InputError(SourceLocation{path, line_no, starts[i]}, names[k], "column given twice");
        }
        col[k] = static_cast<int>(i);
      }
      for (int j : {0, 1, 3}) {
        if (col[j] < 0) {
          throw InputError(SourceLocation{path, line_no, 1}, names[j],
                           "missing column (the header needs t, fx, fz and optionally fy)");
        }
      }
      columns = fields.size();
      continue;
    }
    if (fields.size() != columns) {
      std::ostringstream os;
      os << "expected " << columns << " fields as the header says, got " << fields.size();
      throw InputError(SourceLocation{path, line_no, 1}, "", os.str());
    }
    double v[4] = {0, 0, 0, 0};
    for (int j = 0; j < 4; ++j) {
      if (col[j] < 0) continue;
      if (!ParseFinite(fields[col[j]], &v[j])) {
        throw InputError(SourceLocation{path, line_no, starts[col[j]]}, names[j],
                         "expected a finite number, got '" + Trim(fields[col[j]]) + "'");
      }
    }
    if (!s.t.empty() && !(v[0] > s.t.back())) {
      std::ostringstream os;
      os << "times not strictly increasing: " << v[0] << " s after " << s.t.back() << " s";
      throw InputError(SourceLocation{path, line_no, starts[col[0]]}, "t", os.str());
    }
    for (int j = 1; j < 4; ++j) {
      if (std::abs(v[j]) > kMaxForce) {
        std::ostringstream os;
        os << "|" << v[j] << "| N above " << kMaxForce << " N";
        throw InputError(SourceLocation{path, line_no, starts[col[j]]}, names[j], os.str());
      }
    }
    if (s.t.size() >= kMaxSeriesSamples) {
      throw InputError(SourceLocation{path, line_no, 1}, "",
                       "more than " + std::to_string(kMaxSeriesSamples) + " samples");
    }
    s.t.push_back(v[0]);
    s.force.emplace_back(v[1], v[2], v[3]);
  }
  if (columns == 0) throw InputError(SourceLocation{path, 1, 1}, "", "no header line (t, fx, fz[, fy])");
  if (s.t.empty()) throw InputError(SourceLocation{path, line_no, 1}, "", "no samples");
  return s;
}

void ReadScenarioLoads(const YamlMap& m, std::vector<PointLoad>* point_loads,
                       ScenarioLoads* loads, std::vector<InputFile>* files) {
  if (m.has("point_loads")) ReadPointLoads(m.getSeq("point_loads"), point_loads);
  if (m.has("payload_schedule")) {
    loads->payload = ReadPayloadSchedule(m.getMap("payload_schedule"));
  }
  if (m.has("tip_force")) {
    const YamlMap tm = m.getMap("tip_force");
    const YamlValue fv = tm.get("file");
    const std::string path = ResolveBesides(fv.location().file, fv.asString());
    std::string content;
    try {
      content = ReadWholeFile(path);
    } catch (const std::runtime_error& e) {
      fv.fail(e.what());
    }
    auto series = std::make_shared<TipForceSeries>(ParseTipForceCsv(content, path));
    series->frame = tm.getChoice("frame", {"ground", "upper"}) == "upper"
                        ? TipForceSeries::Frame::kUpper
                        : TipForceSeries::Frame::kGround;
    tm.finish();
    if (files) files->push_back(InputFile{path, content});
    loads->tip_force = series;
  }
  if (m.has("digging")) {
    loads->digging = std::make_shared<DiggingLaw>(ReadDiggingLaw(m.getMap("digging")));
  }
  if (m.has("bucket_ground")) {
    loads->bucket_ground =
        std::make_shared<BucketGroundContact>(ReadBucketGround(m.getMap("bucket_ground")));
  }
  m.finish();
}

}  // namespace tiplab
