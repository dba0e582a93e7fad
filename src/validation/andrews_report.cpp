#include "validation/andrews_report.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

#include "validation/andrews_compare.h"
#include "validation/andrews_reference.h"

namespace tiplab::validation {

namespace {

constexpr const char* kNames[7] = {"beta", "theta", "gamma", "phi", "delta", "Omega", "epsilon"};

std::ofstream OpenOrThrow(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return out;
}

std::string CsvName(const AndrewsTrajectory& run) {
  return fmt::format("andrews_{}_{:.0e}.csv", run.method, run.accuracy);
}

void WriteCsv(const AndrewsTrajectory& run, const std::filesystem::path& file) {
  std::ofstream out = OpenOrThrow(file);
  out << "t";
  for (const char* n : kNames) out << ",q_" << n;
  for (const char* n : kNames) out << ",v_" << n;
  out << "\n";
  for (std::size_t k = 0; k < run.time.size(); ++k) {
    out << fmt::format("{:.17g}", run.time[k]);
    for (double x : run.q[k]) out << fmt::format(",{:.17g}", x);
    for (double x : run.v[k]) out << fmt::format(",{:.17g}", x);
    out << "\n";
  }
}

nlohmann::json AgreementJson(const AndrewsAgreement& a) {
  return {{"angle_rel", a.angle_rel},
          {"worst_angle", kNames[a.worst_angle]},
          {"rate_rel_norm", a.rate_rel_norm},
          {"rate_rel_component", a.rate_rel_component},
          {"significant_digits", a.significant_digits}};
}

nlohmann::json RunJson(const AndrewsTrajectory& run) {
  return {{"method", run.method},
          {"accuracy", run.accuracy},
          {"csv", CsvName(run)},
          {"q_end", run.q.back()},
          {"v_end", run.v.back()},
          {"steps", run.steps},
          {"rhs_evaluations", run.rhs_evaluations},
          {"projections", run.projections},
          {"wall_time_s", run.wall_time},
          {"cpu_time_s", run.cpu_time},
          {"max_constraint_error_m", run.max_constraint_error},
          {"vs_reference", AgreementJson(CompareAndrewsToReference(run))}};
}

std::string AgreementRow(const std::string& what, const AndrewsAgreement& a) {
  return fmt::format("| {} | {:.2e} ({}) | {:.2e} | {:.2e} |\n", what, a.angle_rel,
                     kNames[a.worst_angle], a.rate_rel_norm, a.rate_rel_component);
}

}  // namespace

std::string WriteAndrewsReport(const AndrewsValidationResult& result,
                               const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  nlohmann::json json;
  json["problem"] = "Andrews' squeezing mechanism, 0 <= t <= 0.03 s";
  json["reference"] =
      "Test Set for IVP Solvers, Release 2.3 (Univ. Bari, 2006), andrews.f: PSIDE, tol 1e-14";
  json["q_end_reference"] = kAndrewsQEnd;
  json["v_end_reference"] = kAndrewsVEnd;
  json["qdd0_reference"] = kAndrewsQdd0;
  json["qdd0_simbody"] = result.qdd0_simbody;
  json["qdd0_equations"] = result.qdd0_equations;

  std::string md = "# Andrews' squeezing mechanism: Simbody against the published DAE\n\n";
  md += "Angles: max_i |a_i - b_i| / |b_i| (worst angle in brackets); rates: normwise "
        "max_i |dv_i| / max_i |v_i| and componentwise max_i |dv_i / v_i|; at t = 0.03 s.\n\n";
  md += "Initial accelerations (rad/s^2): ";
  md += fmt::format("reference q''1 = {:.15g}, q''2 = {:.15g}; Simbody {:.15g}, {:.15g}; "
                    "equations {:.15g}, {:.15g}.\n\n",
                    kAndrewsQdd0[0], kAndrewsQdd0[1], result.qdd0_simbody[0],
                    result.qdd0_simbody[1], result.qdd0_equations[0], result.qdd0_equations[1]);
  for (const AndrewsCase& c : result.cases) {
    nlohmann::json jc;
    jc["accuracy"] = c.accuracy;
    md += fmt::format("## Accuracy {:.0e}\n\n", c.accuracy);
    md += "| method | steps | rhs evals | projections | wall time (s) | CPU time (s) | "
          "max abs g(q) (m) |\n|---|---|---|---|---|---|---|\n";
    for (const AndrewsTrajectory& run : c.runs) {
      WriteCsv(run, dir / CsvName(run));
      jc["runs"].push_back(RunJson(run));
      md += fmt::format("| {} | {} | {} | {} | {:.4f} | {:.4f} | {:.1e} |\n", run.method,
                        run.steps, run.rhs_evaluations, run.projections, run.wall_time,
                        run.cpu_time, run.max_constraint_error);
    }
    md += "\n| comparison | angles | rates (norm) | rates (component) |\n|---|---|---|---|\n";
    const AndrewsTrajectory& dae = c.runs.back();
    for (std::size_t i = 0; i + 1 < c.runs.size(); ++i) {
      const AndrewsAgreement a = CompareAndrewsAtEnd(c.runs[i], dae);
      jc["agreement"].push_back({{"a", c.runs[i].method}, {"b", dae.method},
                                 {"at", AgreementJson(a)}});
      md += AgreementRow(c.runs[i].method + " vs " + dae.method, a);
    }
    for (const AndrewsTrajectory& run : c.runs) {
      md += AgreementRow(run.method + " vs reference", CompareAndrewsToReference(run));
    }
    md += "\n";
    json["cases"].push_back(jc);
  }
  OpenOrThrow(dir / "andrews_summary.json") << json.dump(2) << "\n";
  OpenOrThrow(dir / "andrews_summary.md") << md;
  return md;
}

}  // namespace tiplab::validation
