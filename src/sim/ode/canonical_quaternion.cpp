#include "sim/ode/canonical_quaternion.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace pdw::ode {
namespace {

// The step loop canonicalises every body after every step, and the quaternions it meets come out
// of ODE's normalisation: their squared lengths lie within a few ulps of 1.  There the factor
// 1 / sqrt(l) is looked up instead of computed: the square root and the division, one after the
// other, were most of the canonicalisation's time (their latency, not their instruction count:
// docs/results/benchmarks.md, "2026-12-24, evening").  The table holds the very same expression's
// value for each of the 2·table_half doubles nearest 1, so a lookup is that expression bit for bit.
constexpr std::int64_t table_half = 64;
constexpr std::int64_t one_bits = std::bit_cast<std::int64_t>(1.0);

double computed_reciprocal_length(double l) { return 1.0 / std::sqrt(l); }

struct ReciprocalLengthTable {
  std::array<double, 2 * table_half> factor{};
  ReciprocalLengthTable() {
    for (std::int64_t d = -table_half; d < table_half; ++d)
      factor[d + table_half] = computed_reciprocal_length(std::bit_cast<double>(one_bits + d));
  }
};

const ReciprocalLengthTable& reciprocal_length_table() {
  static const ReciprocalLengthTable table;
  return table;
}

inline double reciprocal_length(double l, const ReciprocalLengthTable& table) {
  const std::int64_t d = std::bit_cast<std::int64_t>(l) - one_bits;  // doubles in order: consecutive bits
  if (d >= -table_half && d < table_half) return table.factor[d + table_half];
  return computed_reciprocal_length(l);
}

// A quaternion's components as four scalars, so the passes below stay in registers: through memory
// (copy, normalise, compare, copy back) each pass waited on the stores of the one before it.
struct Components {
  double w, x, y, z;
  bool operator==(const Components&) const = default;  // == on doubles, as std::equal compares
};

// One pass of ODE's normalisation: true when c is a fixed point of it, else c normalised.
inline bool settled(Components& c, const ReciprocalLengthTable& table) {
  const double l = c.w * c.w + c.x * c.x + c.y * c.y + c.z * c.z;
  Components n;
  if (l > 0.0) {
    const double r = reciprocal_length(l, table);
    if (r == 1.0) return true;  // c·1 is c
    n = {c.w * r, c.x * r, c.y * r, c.z * r};
  } else {  // no length: ODE's own handling
    dQuaternion q{c.w, c.x, c.y, c.z};
    dNormalize4(q);
    n = {q[0], q[1], q[2], q[3]};
  }
  if (n == c) return true;
  c = n;
  return false;
}

}  // namespace

double reciprocal_length_as_ode(double l) { return reciprocal_length(l, reciprocal_length_table()); }

void normalise_quaternion_as_ode(dQuaternion q) {
  const double l = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(l > 0.0)) {
    dNormalize4(q);
    return;
  }
  const double r = reciprocal_length_as_ode(l);
  for (int k = 0; k < 4; ++k) q[k] *= r;
}

// Renormalising usually reaches a fixed point within two passes; where it cycles, nudging by an
// ulp breaks the cycle.  The rotation moves by ~1e-16 rad, far below anything the simulation
// resolves.
bool make_fixed_point_of_normalise(const dReal* q, dQuaternion fixed) {
  const ReciprocalLengthTable& table = reciprocal_length_table();
  const Components start{q[0], q[1], q[2], q[3]};
  Components c = start;
  for (int attempt = 0; attempt < 16; ++attempt) {
    int pass = 0;
    while (pass < 4 && !settled(c, table)) ++pass;
    if (pass < 4) break;
    double& nudged = attempt % 4 == 0 ? c.w : attempt % 4 == 1 ? c.x : attempt % 4 == 2 ? c.y : c.z;
    nudged = std::nextafter(nudged, 2.0);
  }
  fixed[0] = c.w, fixed[1] = c.x, fixed[2] = c.y, fixed[3] = c.z;
  return !(c == start);
}

}  // namespace pdw::ode
