// Fuzz-style robustness of the model loader: deterministic, seeded mutations of both bundled
// model files. Every mutated text must either load or be rejected with tiplab::InputError; any
// other exception fails the test, and a crash fails the whole test program.
//
// Random numbers: std::mt19937_64 raw output only (fixed by the standard, unlike the
// std::*_distribution classes), seeded per case with splitmix64(base seed + case index), so a
// failing case can be rerun alone from the index printed in the message.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/excavator_kinematics.h"
#include "model/model_loader.h"
#include "model/model_text.h"
#include "common/text_mutations.h"

namespace tiplab {
namespace {

using tiplab::testing::JoinLines;
using tiplab::testing::ModelPath;
using tiplab::testing::ReadTextFile;
using tiplab::testing::SplitLines;
using tiplab::testing::kNumMutations;
using tiplab::testing::Mutate;
using tiplab::testing::Mutation;
using tiplab::testing::MutationName;
using tiplab::testing::NumberTokens;
using tiplab::testing::Pick;
using tiplab::testing::SplitMix64;

constexpr std::uint64_t kBaseSeed = 0x7469706c6162ULL;  // "tiplab"
// Cases per model file: 2 x 1500 take about 3.5 s of processor time on the 2-core machine.
// A longer search: build with -DTIPLAB_FUZZ_CASES_PER_MODEL=100000 (the time check then fails).
#ifndef TIPLAB_FUZZ_CASES_PER_MODEL
#define TIPLAB_FUZZ_CASES_PER_MODEL 1500
#endif
constexpr int kCasesPerModel = TIPLAB_FUZZ_CASES_PER_MODEL;
// Whole-test budget of processor time (about 3.5 s measured), so that a slow loader shows.
// Processor time, not wall time: the 2-core build machine runs other builds beside the tests.
// AddressSanitizer builds (preset asan) run about 3 times slower: 9.6 s measured.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kCpuBudgetSeconds = 30.0;
#else
constexpr double kCpuBudgetSeconds = 10.0;
#endif

struct Tally {
  int loaded = 0, rejected = 0;
};

// Runs `cases` cases on one bundled file; each applies `stack` mutations in a row (the first of
// the kind cycling with the case index, the others drawn from the case's generator).
void FuzzModel(const std::string& file, std::uint64_t seed_offset, int cases, int stack,
               std::array<Tally, kNumMutations>* tally) {
  const std::string text = ReadTextFile(ModelPath(file));
  for (int c = 0; c < cases; ++c) {
    const std::uint64_t seed = SplitMix64(kBaseSeed + seed_offset + static_cast<std::uint64_t>(c));
    std::mt19937_64 rng(seed);
    const auto kind = static_cast<Mutation>(c % kNumMutations);
    std::string what;
    std::string mutated = Mutate(text, kind, rng, &what);
    for (int k = 1; k < stack; ++k) {
      std::string more;
      const auto next = static_cast<Mutation>(Pick(rng, kNumMutations));
      // Replacing a number needs one; a heavily mutated text may have none left.
      if (next == Mutation::kReplaceNumber && NumberTokens(mutated).empty()) continue;
      if (mutated.empty()) break;
      mutated = Mutate(mutated, next, rng, &more);
      what += "; " + more;
    }
    const std::string where = file + " case " + std::to_string(c) + " (" + what + ")";
    try {
      const ExcavatorModel m = ParseModel(mutated, "fuzz.yaml");
      // A model that loads must be usable: its reference pose computes, without NaN.
      const ExcavatorKinematics kin(m);
      const auto ref = kin.completeLinkage(MechanismState{});
      ASSERT_TRUE(ref.ok()) << where << ": " << ref.reason;
      const Eigen::Vector3d cog = kin.calcCentreOfMass(ref.value, SwingState{});
      ASSERT_TRUE(cog.allFinite()) << where << ": centre of mass " << cog.transpose();
      ++(*tally)[static_cast<int>(kind)].loaded;
    } catch (const InputError& e) {
      // The message must name the file it came from.
      ASSERT_EQ(std::string(e.what()).rfind("fuzz.yaml", 0), 0u) << where << ": " << e.what();
      ++(*tally)[static_cast<int>(kind)].rejected;
    } catch (const std::exception& e) {
      FAIL() << where << ": threw a non-InputError: " << e.what();
    } catch (...) {
      FAIL() << where << ": threw a non-standard exception";
    }
  }
}

TEST(ModelFuzz, EveryMutationLoadsOrIsAnInputError) {
  const std::clock_t start = std::clock();
  std::array<Tally, kNumMutations> tally{};
  FuzzModel("paper_scale.yaml", 0, kCasesPerModel, 1, &tally);
  FuzzModel("full_size.yaml", 1000003, kCasesPerModel, 1, &tally);
  const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  int loaded = 0, rejected = 0;
  for (int k = 0; k < kNumMutations; ++k) {
    std::printf("  %-20s loaded %4d  rejected %4d\n", MutationName(static_cast<Mutation>(k)),
                tally[k].loaded, tally[k].rejected);
    loaded += tally[k].loaded;
    rejected += tally[k].rejected;
  }
  std::printf("  %d cases in %.2f s of processor time\n", loaded + rejected, seconds);
  EXPECT_EQ(loaded + rejected, 2 * kCasesPerModel);
  // The mutations must exercise both outcomes: all-rejected would mean the base text is broken,
  // all-loaded that the mutations miss the file's content.
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, loaded);
  EXPECT_LT(seconds, kCpuBudgetSeconds);
}

// Two to four mutations in a row reach texts that a single one cannot (a line deleted and
// another indented, bytes inserted into a swapped line, ...).
TEST(ModelFuzz, StackedMutationsLoadOrAreInputErrors) {
  std::array<Tally, kNumMutations> tally{};
  for (int stack = 2; stack <= 4; ++stack) {
    const std::uint64_t offset = 7000000 + 100000 * static_cast<std::uint64_t>(stack);
    FuzzModel("paper_scale.yaml", offset, kCasesPerModel / 6, stack, &tally);
    FuzzModel("full_size.yaml", offset + 50000, kCasesPerModel / 6, stack, &tally);
  }
  int loaded = 0, rejected = 0;
  for (const Tally& t : tally) loaded += t.loaded, rejected += t.rejected;
  EXPECT_EQ(loaded + rejected, 6 * (kCasesPerModel / 6));
  EXPECT_GT(rejected, 0);
}

// The same seed gives the same mutated text (the mutations use raw mt19937_64 output only).
TEST(ModelFuzz, MutationsAreDeterministic) {
  const std::string text = ReadTextFile(ModelPath("paper_scale.yaml"));
  for (int k = 0; k < kNumMutations; ++k) {
    std::mt19937_64 a(SplitMix64(kBaseSeed + 7)), b(SplitMix64(kBaseSeed + 7));
    std::string wa, wb;
    EXPECT_EQ(Mutate(text, static_cast<Mutation>(k), a, &wa),
              Mutate(text, static_cast<Mutation>(k), b, &wb));
    EXPECT_EQ(wa, wb);
  }
  // The 10000th raw output of a default-seeded mt19937_64 is fixed by the standard ([rand.predef]).
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ULL);
}

}  // namespace
}  // namespace tiplab
