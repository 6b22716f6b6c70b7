#pragma once
// certificate.json, which `pdw certify --out DIR` writes and `pdw run` keeps beside gait.json: the
// verdict, every check with its numbers, the figures of each walk and the settings it was made with.
//   { "certified": true, "failed_check": null, "verdict": "certified: ...",
//     "checks": [ { "name": "periodic", "passed": true, "detail": "..." }, ... ],
//     "ode": { "period": 2, "transient_steps": 18, "max_multiplier": 0.17 },
//     "exact": { "period": 2, "max_multiplier": 0.21, "fixed_point_distance": 0.01 },
//     "dt": { "dt": 0.0005, "period": 2, "max_multiplier": 0.166 },
//     "fd_step": { "factor": 10, "period": 2, "max_multiplier": 0.17 },
//     "settings": { "steps": 150, "multiplier_tolerance": 0.15, ... } }
// Unknown numbers are null (io/json_numbers.hpp); no period is null.  A walker of the exact model
// only (a mechanism file) has "models": ["exact"], its checks (periodic, orbit, stable, jacobian,
// tolerances), "not_applicable": [ { "name": "exact_period", "why": "..." }, ... ], and "exact",
// "jacobian" (step, max_abs, difference), "tolerances" (factor, max_step_factor, period,
// max_multiplier, fixed_point_distance) and "settings" in place of "ode", "dt" and "fd_step".

#include <filesystem>
#include <nlohmann/json.hpp>

#include "evolve/certify.hpp"

namespace pdw::io {

nlohmann::json certificate_json(const evolve::Certificate& certificate);

// DIR/certificate.json (DIR created), written atomically.
void write_certificate(const std::filesystem::path& dir, const evolve::Certificate& certificate);
// The short form a walker's provenance keeps: certified, failed_check, period, max |λ| (ODE, exact).
nlohmann::json certificate_summary_json(const evolve::Certificate& certificate);

}  // namespace pdw::io
