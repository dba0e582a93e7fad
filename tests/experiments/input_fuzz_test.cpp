// Fuzz-style robustness of the scenario and experiment loaders, like the model one
// (tests/model/model_fuzz_test.cpp): deterministic, seeded mutations of the bundled test
// scenario and experiment. Every mutated text must load or be rejected with InputError naming
// its file; any other exception fails the test, a crash fails the program, and no file may
// take long (a hang shows as the test's timeout; the slowest file's processor time is checked).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/text_mutations.h"
#include "common/yaml_reader.h"
#include "dynamics/scenario.h"
#include "experiments/experiment.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

namespace fs = std::filesystem;
using testing::kNumMutations;
using testing::Mutate;
using testing::Mutation;
using testing::NumberTokens;
using testing::Pick;
using testing::ReadTextFile;
using testing::SplitMix64;

constexpr std::uint64_t kBaseSeed = 0x7363656e6172ULL;  // "scenar"
const std::string kData = std::string(TIPLAB_SOURCE_DIR) + "/tests/experiments/data";
// Per file: a load takes about 1 ms for a scenario and 10 ms for an experiment (one case per
// sweep point); a mutated duration or rate must not make one take seconds (the commanded
// stroke is checked at its extremes, not on a grid). Processor time, with a wide margin for a
// loaded machine and AddressSanitizer builds.
constexpr double kMaxSecondsPerFile = 1.0;

struct Outcome {
  int loaded = 0, rejected = 0;
  double slowest = 0;
};

// Runs `cases` mutated versions of `text`; `load` parses one (the file name in messages must be
// `name`).
template <class Load>
Outcome Fuzz(const std::string& text, const std::string& name, std::uint64_t offset, int cases,
             const Load& load) {
  Outcome out;
  for (int c = 0; c < cases; ++c) {
    std::mt19937_64 rng(SplitMix64(kBaseSeed + offset + static_cast<std::uint64_t>(c)));
    std::string what;
    std::string mutated = Mutate(text, static_cast<Mutation>(c % kNumMutations), rng, &what);
    // Every third case stacks a second mutation.
    if (c % 3 == 2 && !mutated.empty()) {
      const auto next = static_cast<Mutation>(Pick(rng, kNumMutations));
      if (next != Mutation::kReplaceNumber || !NumberTokens(mutated).empty()) {
        std::string more;
        mutated = Mutate(mutated, next, rng, &more);
        what += "; " + more;
      }
    }
    const std::string where = name + " case " + std::to_string(c) + " (" + what + ")";
    const std::clock_t start = std::clock();
    try {
      load(mutated);
      ++out.loaded;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << where << ": " << e.what();
      ++out.rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << where << ": threw a non-InputError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << where << ": threw a non-standard exception";
    }
    const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_LT(seconds, kMaxSecondsPerFile) << where;
    out.slowest = std::max(out.slowest, seconds);
  }
  return out;
}

TEST(InputFuzz, MutatedScenariosLoadOrAreInputErrors) {
  const ExcavatorModel model = LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
  const std::string text = ReadTextFile(kData + "/tiny_scenario.yaml");
  // Replacing numbers matters most here: durations, rates, amplitudes and frequencies.
  const std::string numbers_too =
      text + "# extra numbers for the mutations: 1e9 1e300 0.001 1000\n";
  const Outcome o = Fuzz(numbers_too, "fuzz_scenario.yaml", 0, 1400, [&](const std::string& t) {
    const YamlMap top = ParseYamlString(t, "fuzz_scenario.yaml").asMap();
    if (top.getChoice("kind", {"scenario"}) != "scenario") top.fail("not a scenario file");
    ReadScenario(top.getMap("scenario"), model);
    top.finish();
  });
  std::printf("  scenarios: loaded %d, rejected %d, slowest %.4f s\n", o.loaded, o.rejected, o.slowest);
  EXPECT_GT(o.loaded, 0);
  EXPECT_GT(o.rejected, o.loaded);
}

TEST(InputFuzz, MutatedExperimentsLoadOrAreInputErrors) {
  const fs::path dir = fs::temp_directory_path() / ("tiplab_input_fuzz_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(kData + "/tiny_scenario.yaml", dir / "tiny_scenario.yaml",
                fs::copy_options::overwrite_existing);
  std::string text = ReadTextFile(kData + "/tiny_experiment.yaml");
  text.replace(text.find("../../../models/"), 16, std::string(TIPLAB_SOURCE_DIR) + "/models/");
  const std::string file = (dir / "fuzz_experiment.yaml").string();
  const Outcome o = Fuzz(text, "fuzz_experiment.yaml", 1000003, 150, [&](const std::string& t) {
    std::ofstream(file, std::ios::binary) << t;
    LoadExperiment(file);
  });
  fs::remove_all(dir);
  std::printf("  experiments: loaded %d, rejected %d, slowest %.4f s\n", o.loaded, o.rejected, o.slowest);
  EXPECT_GT(o.loaded, 0);
  EXPECT_GT(o.rejected, 0);
}

}  // namespace
}  // namespace tiplab
