#include "common/number_format.h"

#include <charconv>
#include <cmath>

namespace tiplab {

void AppendG17(double v, std::string* out) {
  // "%.17g" needs at most 24 characters ("-1.2345678901234567e-308").
  char buf[32];
  char* end;
  if (std::isnan(v)) {
    // to_chars writes "nan" or "-nan" as printf does; spelled out so that the sign rule is
    // visible (the sign bit decides, as for printf).
    end = buf;
    if (std::signbit(v)) *end++ = '-';
    *end++ = 'n', *end++ = 'a', *end++ = 'n';
  } else {
    end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17).ptr;
  }
  out->append(buf, end);
}

void AppendInt(long v, std::string* out) {
  char buf[24];
  out->append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace tiplab
