#include "experiments/output_files.h"

#include "common/build_info.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

namespace tiplab {
namespace {

// The experiment file as experiment.json records it: relative to the root of the checkout that
// holds it (the nearest parent folder with a .git entry), else absolute; symlinks resolved.
// So `experiments/x.yaml`, `./experiments/x.yaml` and `/abs/repo/experiments/x.yaml` give the
// same bytes, in any clone of the project and from any working directory.
std::string RecordedExperimentPath(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(file), ec);
  if (ec) return file;  // loaded a moment ago, so this does not happen; keep the typed form then
  for (fs::path dir = p.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / ".git", ec)) return p.lexically_relative(dir).generic_string();
    if (dir == dir.root_path()) break;
  }
  return p.generic_string();
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::string HashText(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

void WriteProvenance(const ExperimentSpec& e, const std::string& out) {
  nlohmann::ordered_json id;
  id["name"] = e.name;
  id["hash"] = HashText(e.canonical);
  id["experiment_file"] = RecordedExperimentPath(e.file);
  id["cases"] = e.caseCount();
  id["paper_claims"] = e.paper_claims;
  WriteFileAtomically(out + "/experiment.json", id.dump(2) + "\n");
  WriteFileAtomically(out + "/experiment.resolved.txt", e.canonical + "\n");
  const auto dump = [](const YAML::Node& n) {
    YAML::Emitter em;
    em << n;
    return std::string(em.c_str()) + "\n";
  };
  WriteFileAtomically(out + "/model.yaml", dump(e.model));
  WriteFileAtomically(out + "/estimator_model.yaml", dump(e.estimator_model));
  nlohmann::ordered_json p;
  p["git_revision"] = GitRevision();
  p["simbody"] = SimbodyVersion();
  p["yaml_cpp"] = "0.7";
  p["fmt"] = FMT_VERSION;
  p["compiler"] = __VERSION__;
  p["seed_base"] = std::to_string(e.seed_base);
  p["seed_count"] = e.seed_count;
  p["seed_rule"] = "case seed = splitmix64 mix of (base + (seed_index + 1) * 0x9E3779B97F4A7C15)";
  WriteFileAtomically(out + "/provenance.json", p.dump(2) + "\n");
}

}  // namespace tiplab
