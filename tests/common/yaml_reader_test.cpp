#include "common/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tiplab {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlReader, ReadsKnownKeysAndRejectsUnknownOnes) {
  const YamlMap m = ParseYamlString("a: 1.5\nb: 2\n", "t.yaml").asMap();
  EXPECT_DOUBLE_EQ(m.getDouble("a"), 1.5);
  EXPECT_THAT(ErrorOf([&] { m.finish(); }), MatchesRegex("t\\.yaml:2:1: b: unknown key.*"));
}

TEST(YamlReader, RejectsDuplicateKeysWithTheSecondOnesLine) {
  EXPECT_THAT(ErrorOf([] { ParseYamlString("a: 1\nb: 2\na: 3\n", "d.yaml").asMap(); }),
              MatchesRegex("d\\.yaml:3:1: a: duplicate key"));
}

TEST(YamlReader, RejectsNanInfAndText) {
  for (const char* bad : {".nan", ".inf", "-.inf", "1e999", "abc", "0x10", "[1, 2]"}) {
    const YamlMap m = ParseYamlString(std::string("x: ") + bad + "\n", "n.yaml").asMap();
    EXPECT_THAT(ErrorOf([&] { m.getDouble("x"); }), MatchesRegex("n\\.yaml:1:4: x: expected .*"))
        << bad;
  }
}

TEST(YamlReader, MissingKeyNamesTheMappingAndThePath) {
  const YamlMap m = ParseYamlString("outer:\n  inner: 1\n", "m.yaml").asMap();
  const YamlMap outer = m.getMap("outer");
  EXPECT_THAT(ErrorOf([&] { outer.getDouble("other"); }),
              MatchesRegex("m\\.yaml:2:3: outer\\.other: missing required key"));
}

TEST(YamlReader, SyntaxErrorsCarryLineAndColumn) {
  EXPECT_THAT(ErrorOf([] { ParseYamlString("a: [1, 2\nb: 3\n", "s.yaml"); }),
              HasSubstr("s.yaml:"));
  EXPECT_THAT(ErrorOf([] { ParseYamlString("a: [1, 2\nb: 3\n", "s.yaml"); }),
              HasSubstr("YAML syntax error"));
}

TEST(YamlReader, RangeChecksSayWhatWasExpected) {
  const YamlMap m = ParseYamlString("p: -1\nq: 0\nr: 5\n", "r.yaml").asMap();
  EXPECT_THAT(ErrorOf([&] { m.getPositive("p"); }), HasSubstr("r.yaml:1:4: p: must be positive"));
  EXPECT_THAT(ErrorOf([&] { m.getPositive("q"); }), HasSubstr("must be positive"));
  EXPECT_DOUBLE_EQ(m.getNonNegative("q"), 0.0);
  EXPECT_THAT(ErrorOf([&] { m.getInRange("r", 0, 1); }), HasSubstr("must lie in [0, 1]"));
}

TEST(YamlReader, BooleansAreStrict) {
  const YamlMap m = ParseYamlString("a: true\nb: yes\n", "b.yaml").asMap();
  EXPECT_TRUE(m.getBool("a"));
  EXPECT_THAT(ErrorOf([&] { m.getBool("b"); }), HasSubstr("expected true or false"));
}

}  // namespace
}  // namespace tiplab
