// Fast text for numbers in the large CSV outputs (the 1 kHz truth.csv): the same characters as
// printf's "%.17g" (and fmt's "{:.17g}", which the files were written with before), so that a
// double read back is the same double and committed files keep their bytes. std::to_chars does
// the work: no locale, no allocation, no format-string parsing.
#pragma once

#include <string>

namespace tiplab {

// Appends v as "%.17g" would print it ("nan", "-nan", "inf", "-inf" for non-finite values).
void AppendG17(double v, std::string* out);
// Appends the decimal form of an integer.
void AppendInt(long v, std::string* out);

}  // namespace tiplab
