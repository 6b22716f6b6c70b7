#pragma once
// A body's quaternion as a fixed point of ODE's own normalisation (dNormalize4), which ODE applies
// to every quaternion it is given: with one, state() -> set_state() is exact.  ODE's normalisation
// is written out here with the same operations in the same order, so the same bits (a test
// compares the two), without a library call per pass.

#include <ode/ode.h>

namespace pdw::ode {

// ODE's dNormalize4 (dxSafeNormalize4 in its odemath.cpp) bit for bit.  A quaternion with no
// length is left to ODE, which reports it.
void normalise_quaternion_as_ode(dQuaternion q);

// 1 / sqrt(l), the factor ODE's normalisation scales a quaternion of squared length l by, bit for
// bit.  Exposed for the test that its table holds that factor.
double reciprocal_length_as_ode(double l);

// Puts in `fixed` a quaternion that normalise_quaternion_as_ode leaves unchanged, as close to q as
// rounding allows; returns whether it differs from q.
bool make_fixed_point_of_normalise(const dReal* q, dQuaternion fixed);

}  // namespace pdw::ode
