#pragma once
// The integration steps pdw takes, wherever dt is set (sim.dt, robustness.second_dt, every --dt,
// crosscheck's time steps), defined once: below 1e-6 a minute's walk is 6e7 steps (crosscheck at
// 1e-9 ran for minutes), above 0.1 the joints pull apart (0.5 did).  simulate() itself takes any
// dt > 0: the fault-injection tests need one that ODE fails on.

namespace pdw {

inline constexpr double min_dt = 1e-6, max_dt = 0.1;

}  // namespace pdw
