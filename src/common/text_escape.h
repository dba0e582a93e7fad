// Escaping of text fields for the report formats the project writes.
#pragma once

#include <string>

namespace tiplab {

// One CSV field (RFC 4180): quoted when it holds a comma, a quote, a CR or an LF; quotes doubled.
std::string CsvField(const std::string& s);
// LaTeX text mode: every special character (\ { } $ & % # _ ^ ~) made literal.
std::string TexEscape(const std::string& s);
// A Markdown table cell: '|' escaped, line breaks as spaces.
std::string MarkdownCell(const std::string& s);

}  // namespace tiplab
