#include <gtest/gtest.h>

#include "common/text_escape.h"

namespace tiplab {
namespace {

TEST(TextEscape, CsvQuotesOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField(""), "");
}

TEST(TextEscape, CsvQuotedAlwaysQuotes) {
  EXPECT_EQ(CsvQuoted("plain"), "\"plain\"");
  EXPECT_EQ(CsvQuoted(""), "\"\"");
  EXPECT_EQ(CsvQuoted("say \"hi\", then,"), "\"say \"\"hi\"\", then,\"");
}

TEST(TextEscape, TexEscapesEverySpecialCharacter) {
  EXPECT_EQ(TexEscape("a_b%c&d#e"), "a\\_b\\%c\\&d\\#e");
  EXPECT_EQ(TexEscape("{x}$y$"), "\\{x\\}\\$y\\$");
  EXPECT_EQ(TexEscape("a\\b"), "a\\textbackslash{}b");
  EXPECT_EQ(TexEscape("x^2~y"), "x\\textasciicircum{}2\\textasciitilde{}y");
}

TEST(TextEscape, MarkdownCellEscapesPipesAndBreaks) {
  EXPECT_EQ(MarkdownCell("a|b\nc"), "a\\|b c");
}

}  // namespace
}  // namespace tiplab
