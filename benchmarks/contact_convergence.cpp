// Convergence of the ground truth's contact on the paper cases (Tables 3 and 4, 1 Hz): the
// tables of docs/ground-truth.md, "Convergence of the contact". An experiment that times itself
// (not a timed test). Usage, from the build tree:
//   ./build/opt/benchmarks/contact_convergence rigid [drive=kinematic] [duration=3]
//     the `rigid` ground at 1x, 3x, 10x, 30x, 100x its stiffness (static sinkage 10 um / factor,
//     damping for the same damping ratio): CoP (U) against the rigid-base ZMP (the same
//     mechanism with U locked) while every contact row carries load, and against the stiffest.
//   ./build/opt/benchmarks/contact_convergence soil [drive=kinematic] [soil=lete_sand] [memory]
//     a plastic soil. memory = envelope (default): the envelope memory at merging tolerances
//     (CONTACT_STUDY_TOLS, default 1e-5,3e-6,1e-6,3e-7,1e-7,0) and sections
//     (CONTACT_STUDY_SECTIONS, default 1) and memory step caps (CONTACT_STUDY_MAX_STEPS,
//     undercarriage.soil_memory_max_step, default 0 = none), against tolerance 0 at 16 sections
//     with the step capped at CONTACT_STUDY_REF_MAX_STEP (default 2e-4 s); memory = nodes: the node memory at
//     8 .. 256 sections (CONTACT_STUDY_SECTIONS) against the last. Tip time, CoP against the
//     reference, steps, CPU time of the run.
#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/simulate.h"
#include "model/model_loader.h"

namespace {

using namespace tiplab;

const std::string kSrc = TIPLAB_SOURCE_DIR;

ExcavatorModel ModelWithGround(const std::string& ground, int sections,
                               const std::string& memory = "", double tolerance = -1) {
  std::ifstream in(kSrc + "/models/paper_scale.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  if (!ground.empty()) {
    const auto a = t.find("\nground:");
    const auto b = t.find("\n\n", a + 1);
    t = t.substr(0, a) + "\nground: " + ground + (b == std::string::npos ? "\n" : t.substr(b));
  }
  t = std::regex_replace(t, std::regex("contact_sections: \\d+"),
                         "contact_sections: " + std::to_string(sections));
  ExcavatorModel m = ParseModel(t, "paper_scale_edited.yaml");
  if (!memory.empty()) m.undercarriage.soil_memory = memory;
  if (tolerance >= 0) m.undercarriage.soil_memory_tolerance = tolerance;
  return m;
}

std::vector<double> NumberList(const char* env, std::vector<double> fallback) {
  const char* f = std::getenv(env);
  if (f == nullptr) return fallback;
  std::vector<double> out;
  std::stringstream in(f);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::atof(item.c_str()));
  return out;
}

Scenario PaperCase(int table, const ExcavatorModel& m, const std::string& drive, double duration) {
  Scenario sc = LoadScenarioFile(kSrc + (table == 3 ? "/experiments/scenarios/paper_table3_stable.yaml"
                                                    : "/experiments/scenarios/paper_table4_unstable.yaml"),
                                 m);
  sc.drive = drive == "hydraulic" ? DriveMode::kHydraulic : DriveMode::kKinematic;
  if (duration > 0) sc.duration = duration;
  if (const char* a = std::getenv("CONTACT_STUDY_ACCURACY")) sc.integrator.accuracy = std::atof(a);
  return sc;
}

struct Run {
  SimulationResult r;
  double max_pitch = 0;
  double cpu = 0;  // process CPU time of the run [s] (one thread)
};

Run RunCase(const ExcavatorModel& m, const Scenario& sc, bool lock = false) {
  const std::clock_t c0 = std::clock();
  ExcavatorSystem sys(m, sc);
  if (lock) sys.lockUndercarriage();
  Run out{Simulate(sys), 0.0, 0.0};
  out.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  for (const TruthRecord& x : out.r.records) out.max_pitch = std::max(out.max_pitch, std::abs(x.pitch));
  return out;
}

// Max distance of the CoP (U) of two runs over the records where both are within 10 deg of
// level [m].
double MaxCopDiff(const SimulationResult& a, const SimulationResult& b) {
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.records.size(), b.records.size()); ++i) {
    const TruthRecord &ra = a.records[i], &rb = b.records[i];
    if (std::abs(ra.pitch) > 0.1745 || std::abs(rb.pitch) > 0.1745) continue;
    worst = std::max(worst, (ra.cop_U - rb.cop_U).norm());
  }
  return worst;
}

std::string Tip(const Run& r) {
  if (!r.r.ok) return "failed: " + r.r.failure;
  return r.r.tipover_time >= 0 ? fmt::format("tips {:.3f}", r.r.tipover_time)
                               : fmt::format("stands ({:.2f} deg)", r.max_pitch * 180 / M_PI);
}

int RigidStudy(const std::string& drive, double duration) {
  const ExcavatorModel base = ModelWithGround("", 1);
  std::vector<double> factors = {1, 3, 10, 30, 100};  // the last is the reference
  if (const char* f = std::getenv("CONTACT_STUDY_FACTORS")) {  // e.g. "1,10,100"
    factors.clear();
    std::stringstream in(f);
    for (std::string item; std::getline(in, item, ',');) factors.push_back(std::atof(item.c_str()));
  }
  std::cout << fmt::format(
      "rigid ground ({:.4g} Pa/m, damping {:.4g} s/m at 1x), {} drive, {} s\n",
      base.ground.stiffness, base.ground.damping, drive, duration);
  std::cout << "| table | stiffness | CoP vs rigid-base ZMP, all rows loaded [mm] (records) | "
               "same, t > 0.05 s [mm] | max CoP diff vs stiffest [mm] | median [mm] | verdict (max pitch) | steps | wall [s] |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  for (int table : {3, 4}) {
    const Scenario sc = PaperCase(table, base, drive, duration);
    const Run ref = RunCase(base, sc, true);  // rigid base: U locked
    std::vector<Run> runs;
    for (double f : factors) {
      ExcavatorModel m = base;
      m.ground.stiffness *= f;
      m.ground.damping *= std::sqrt(f);  // the same damping ratio at the static sinkage / f
      runs.push_back(RunCase(m, sc));
    }
    const int last_row = base.undercarriage.contact_points_along - 1;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const SimulationResult& r = runs[k].r;
      double zmp_all = 0, zmp_late = 0, t_worst = -1;
      int n_all = 0;
      std::vector<double> d;
      for (std::size_t i = 0; i < std::min(r.records.size(), ref.r.records.size()); ++i) {
        const TruthRecord& x = r.records[i];
        const double e = (x.cop_U - ref.r.records[i].zmp_G).norm();
        if (x.first_loaded_row == 0 && x.last_loaded_row == last_row) {
          if (e > zmp_all) t_worst = x.t;
          zmp_all = std::max(zmp_all, e);
          ++n_all;
          if (x.t > 0.05) zmp_late = std::max(zmp_late, e);
        }
        if (i < runs.back().r.records.size()) {
          d.push_back((x.cop_U - runs.back().r.records[i].cop_U).norm());
        }
      }
      std::sort(d.begin(), d.end());
      const double median = d.empty() ? 0.0 : d[d.size() / 2];
      std::cerr << fmt::format("T{} {:g}x: worst CoP-ZMP at t = {:.3f} s\n", table, factors[k], t_worst);
      std::cout << fmt::format("| T{} | {:g}x | {:.4f} ({}) | {:.4f} | {:.3f} | {:.4f} | {} | {} | {:.1f} |\n",
                               table, factors[k], 1e3 * zmp_all, n_all, 1e3 * zmp_late,
                               1e3 * MaxCopDiff(r, runs.back().r), 1e3 * median, Tip(runs[k]),
                               r.stats.steps_taken, r.stats.wall_seconds);
    }
  }
  return 0;
}

int SoilStudy(const std::string& drive, const std::string& soil, const std::string& memory) {
  const std::string ground = "{type: soil, name: " + soil +
                             ", damping: 20.0, friction: {model: bristle, damping_time: 0.005}}";
  struct Config {
    int sections;
    double tol, max_step;
  };
  std::vector<Config> configs;
  if (memory == "nodes") {
    for (double n : NumberList("CONTACT_STUDY_SECTIONS", {8, 16, 32, 64, 128, 256})) {
      configs.push_back({static_cast<int>(n), -1, 0});
    }
  } else {
    for (double n : NumberList("CONTACT_STUDY_SECTIONS", {1})) {
      for (double t : NumberList("CONTACT_STUDY_TOLS", {1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 0})) {
        for (double h : NumberList("CONTACT_STUDY_MAX_STEPS", {0})) {
          configs.push_back({static_cast<int>(n), t, h});
        }
      }
    }
    const double ref_step = NumberList("CONTACT_STUDY_REF_MAX_STEP", {2e-4})[0];  // 0: no cap
    configs.push_back({16, 0, ref_step});
  }
  std::cout << fmt::format("soil {}, {} drive, {} memory; the last row is the reference\n", soil,
                           drive, memory);
  std::cout << "| table | sections | tolerance [m] | max step [s] | tip [s] | max CoP diff vs ref [mm] | "
               "steps | CPU [s] | wall [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int table : {3, 4}) {
    std::vector<Run> runs;
    for (const Config& c : configs) {
      ExcavatorModel m = ModelWithGround(ground, c.sections, memory, c.tol);
      m.undercarriage.soil_memory_max_step = c.max_step;  // the envelope's step cap; 0: none
      runs.push_back(RunCase(m, PaperCase(table, m, drive, 0)));
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Config& c = configs[k];
      std::cout << fmt::format("| T{} | {} | {} | {} | {} | {:.4f} | {} | {:.2f} | {:.1f} |\n", table,
                               c.sections, c.tol < 0 ? "-" : fmt::format("{:g}", c.tol),
                               c.max_step > 0 ? fmt::format("{:g}", c.max_step) : "-", Tip(runs[k]),
                               1e3 * MaxCopDiff(runs[k].r, runs.back().r),
                               runs[k].r.stats.steps_taken, runs[k].cpu,
                               runs[k].r.stats.wall_seconds);
      std::cout.flush();
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "soil";
  const std::string drive = argc > 2 ? argv[2] : "kinematic";
  if (what == "rigid") return RigidStudy(drive, argc > 3 ? std::atof(argv[3]) : 3.0);
  if (what == "soil") {
    return SoilStudy(drive, argc > 3 ? argv[3] : "lete_sand", argc > 4 ? argv[4] : "envelope");
  }
  std::cerr << "usage: contact_convergence rigid|soil [kinematic|hydraulic] [duration|soil]\n";
  return 2;
}
