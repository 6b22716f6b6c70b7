#pragma once
// Text that goes into a gnuplot script: quoted strings that gnuplot reads back exactly, numbers
// that round-trip, and file names made from free-form names.
//
// Every string is single-quoted: inside '...' gnuplot expands no backslash escapes, no `command`
// substitution and no @macros; the only special character is the quote itself, written ''.
// Scripts also set the terminal `noenhanced`, so @ ^ _ & { } ~ in titles are drawn as typed.

#include <cstddef>
#include <string>
#include <string_view>

namespace pdw::plot {

// 'text' with ' doubled.  A script command is one line, so control characters (newline, tab, ...)
// become spaces.
std::string single_quoted(std::string_view text);

// Shortest text that reads back to the same double; NaN and infinities as "NaN" (gnuplot skips
// such points rather than failing).
std::string number(double value);

// A file-name stem from a free-form name: letters, digits, '-' and '_' kept, runs of anything
// else become one '_', and a quote becomes "_prime" (theta' -> theta_prime; never empty: "" gives "_").
// At most file_stem_max characters, so that NAME.png stays a valid file name (255 bytes at most)
// whatever the name: a longer one is cut there.
inline constexpr std::size_t file_stem_max = 64;
std::string file_stem(std::string_view name);

}  // namespace pdw::plot
