#pragma once
// The slopes a sweep visits, as a user writes them on the command line (`--slopes`):
//   A:B:STEP    A, A + STEP, A + 2 STEP, ... up to B (B included when it lies on the grid);
//               A <= B, STEP > 0, as in `seq A STEP B` but in the order start:end:step
//   A:B:nN      N slopes evenly spaced from A to B, both included (like numpy.linspace)
//   G           the one slope G
//   G1,G2,...   these slopes, strictly ascending
// Every slope is A + i STEP computed afresh (no accumulated rounding) and kept to 12 significant
// digits, so the slopes print as written.  At most `max_slopes`.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pdw::io {

struct SlopeRange {
  std::string spec;            // as written
  std::vector<double> slopes;  // ascending
  double step = 0.0;           // grid step (for a list: the smallest gap; 0 for one slope)
};

struct SlopeRangeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

inline constexpr std::size_t max_sweep_slopes = 100000;

// What the values are called in messages ("no slopes given"): a grid of other values (basin's
// θ and push) says "values".
struct RangeNouns {
  std::string_view one = "slope", many = "slopes";
};

// Throws SlopeRangeError with a message that quotes the text, names the bad part and says what
// was expected (the caller prefixes the flag's name).  A number too small to be held in full (a
// subnormal double: 1e-320) is refused, not rounded to another value.
SlopeRange parse_slope_range(std::string_view text, std::size_t max_slopes = max_sweep_slopes, RangeNouns nouns = {});

}  // namespace pdw::io
