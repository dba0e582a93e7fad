#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>

#include "common/csv_table.h"
#include "common/input_error.h"

namespace tiplab {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text, bool allow_empty = false) {
  try {
    CsvTable::Parse(text, "f.csv", allow_empty);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsColumnsByName) {
  const CsvTable t = CsvTable::Parse("t,x\n0,1.5\n0.1,-2e-3\n", "f.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("x"), (std::vector<double>{1.5, -2e-3}));
  EXPECT_DOUBLE_EQ(t.at(1, "t"), 0.1);
  EXPECT_TRUE(t.has("x"));
  EXPECT_FALSE(t.has("y"));
}

TEST(CsvTable, RejectsWhatIsNotAWholeNumberNamingLineAndColumn) {
  EXPECT_THAT(ErrorOf("t,x\n0,1\n0.1,0.01abc\n"), HasSubstr("f.csv:3: x: '0.01abc' is not a number"));
  EXPECT_THAT(ErrorOf("t,x\n0.1,0.01,99\n"), HasSubstr("f.csv:2: 3 fields where the header has 2"));
  EXPECT_THAT(ErrorOf("t,x\n0.1\n"), HasSubstr("f.csv:2: 1 fields"));
  EXPECT_THAT(ErrorOf("t,x\n0.1,\n"), HasSubstr("f.csv:2: x: empty field"));
  EXPECT_THAT(ErrorOf("t,,x\n"), HasSubstr("empty column name"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("no header"));
  EXPECT_THAT(ErrorOf("t,x\n1e999,0\n"), HasSubstr("is not a number"));
}

TEST(CsvTable, EmptyFieldsAreNaNWhenAllowed) {
  const CsvTable t = CsvTable::Parse("t,x\n0,\n", "f.csv", true);
  EXPECT_TRUE(std::isnan(t.at(0, "x")));
}

TEST(CsvTable, MissingColumnNamesTheFile) {
  const CsvTable t = CsvTable::Parse("t\n0\n", "f.csv");
  try {
    t.column("x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("f.csv: no column 'x'"));
  }
}

}  // namespace
}  // namespace tiplab
