#pragma once
// Every way pdw writes a double as text, in one place:
//   exact_text        data files (CSV): %.17g, so each value reads back to the same bits and two
//                     runs compare with `cmp`; "inf", "-inf", "nan" (never "-nan")
//   shortest_text     config files, gnuplot data, messages: the shortest text that reads back to
//                     the same double ("0.1", "1e-06"); nothing for NaN and infinities
//   significant_text  for a reader (reports, verdicts, video tags): `digits` significant digits
//   message_text      error messages: shortest_text, and "nan", "inf", "-inf" for the rest
// (JSON values go through nlohmann, which prints the shortest form: io/json_numbers.hpp.)

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

namespace pdw {

inline std::string exact_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::optional<std::string> shortest_text(double v) {
  if (!std::isfinite(v)) return std::nullopt;
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc{}) return std::nullopt;  // cannot happen with 32 characters
  return std::string(buf, end);
}

inline std::string message_text(double v) { return shortest_text(v).value_or(exact_text(v)); }

inline std::string significant_text(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace pdw
