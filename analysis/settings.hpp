#pragma once
// The knobs of the gait analyser, in one plain struct so a config file (TOML) can fill it and a
// report can echo it.  Section-coordinate units are those of the stride map's section (rad and
// rad per time unit for the walkers here); distances between section states are max-norms.

#include <stdexcept>
#include <string>

#include "core/number_text.hpp"

namespace pdw::analysis {

struct AnalysisSettings {
  // Periodicity: the gait has period k when every |x(n+k) - x(n)|_inf over the last
  // `tail_steps` comparisons is <= periodicity_tolerance [section units].
  int max_period = 16;
  int tail_steps = 8;
  double periodicity_tolerance = 1e-6;
  // Transient: steps before |x(n) - limit cycle|_inf stays <= transient_tolerance [section units].
  double transient_tolerance = 1e-6;

  // Newton on P^k(x) - x with a finite-difference Jacobian.
  double finite_difference_step = 1e-6;  // [section units], absolute perturbation per coordinate
  bool central_differences = true;       // O(h^2) instead of O(h); costs 2n instead of n strides
  // A column whose perturbed stride fails (the walker fell or blew up) is retaken with the step
  // divided by 4, up to this many times, before the Jacobian gives up and says why.
  int finite_difference_retries = 2;
  // The finite-difference multipliers are checked once at the converged fixed point against a
  // Jacobian at finite_difference_step x jacobian_check_factor (jacobian_check.hpp): they are
  // reliable when the largest free modulus moves by at most jacobian_check_tolerance and stays
  // on the same side of 1; otherwise no stability is claimed.
  bool check_jacobian = true;
  double jacobian_check_factor = 0.25;
  double jacobian_check_tolerance = 1e-2;
  int newton_max_iterations = 20;
  double newton_tolerance = 1e-11;       // [section units], |P^k(x) - x|_inf at convergence
  // A walk that does not settle within periodicity_tolerance but whose tail spread at some lag k
  // is within this factor of it is nearly periodic: Newton is run on P^k (the smallest such k)
  // anyway and the orbit it finds is reported beside the walk's wander (the verdict stays "not
  // periodic").
  double near_periodic_factor = 10.0;

  // Multipliers of modulus below this are taken as pinned at 0 by the section's constraints
  // (e.g. phi = 2 theta after every heel strike): reported, but left out of the stability test.
  double constraint_multiplier_tolerance = 1e-5;

  // Least-squares multipliers from a plain series use only deviations from the limit cycle
  // larger than lsq_noise_factor x the noise floor (below that the data are noise), of those the
  // lsq_max_pairs closest to the cycle (the most linear), and only singular directions of the
  // deviations above lsq_rank_tolerance x the largest.
  double lsq_noise_factor = 10.0;
  int lsq_max_pairs = 12;
  double lsq_rank_tolerance = 1e-3;

  // Roughness of the stride map (roughness.hpp), probed when asked: difference quotients at
  // roughness_steps_per_decade steps per decade from roughness_min_step to roughness_max_step.
  bool probe_roughness = false;
  double roughness_min_step = 1e-7;
  double roughness_max_step = 1e-2;
  int roughness_steps_per_decade = 2;
};

// Throws std::invalid_argument naming the first bad field, its value and what was expected.
inline void validate(const AnalysisSettings& s) {
  auto bad = [](const std::string& field, double value, const std::string& expected) {
    throw std::invalid_argument("analysis settings: " + field + " = " + message_text(value) +
                                ", expected " + expected);
  };
  if (s.max_period < 1 || s.max_period > 64) bad("max_period", s.max_period, "1..64");
  if (s.tail_steps < 1) bad("tail_steps", s.tail_steps, ">= 1");
  if (!(s.periodicity_tolerance > 0)) bad("periodicity_tolerance", s.periodicity_tolerance, "> 0");
  if (!(s.transient_tolerance > 0)) bad("transient_tolerance", s.transient_tolerance, "> 0");
  if (!(s.finite_difference_step > 0)) bad("finite_difference_step", s.finite_difference_step, "> 0");
  if (s.finite_difference_retries < 0) bad("finite_difference_retries", s.finite_difference_retries, ">= 0");
  if (!(s.jacobian_check_factor > 0 && s.jacobian_check_factor < 1))
    bad("jacobian_check_factor", s.jacobian_check_factor, "in (0, 1)");
  if (!(s.jacobian_check_tolerance > 0)) bad("jacobian_check_tolerance", s.jacobian_check_tolerance, "> 0");
  if (s.newton_max_iterations < 0) bad("newton_max_iterations", s.newton_max_iterations, ">= 0");
  if (!(s.near_periodic_factor >= 1)) bad("near_periodic_factor", s.near_periodic_factor, ">= 1");
  if (!(s.newton_tolerance > 0)) bad("newton_tolerance", s.newton_tolerance, "> 0");
  if (!(s.constraint_multiplier_tolerance >= 0))
    bad("constraint_multiplier_tolerance", s.constraint_multiplier_tolerance, ">= 0");
  if (!(s.lsq_noise_factor >= 1)) bad("lsq_noise_factor", s.lsq_noise_factor, ">= 1");
  if (s.lsq_max_pairs < 2) bad("lsq_max_pairs", s.lsq_max_pairs, ">= 2");
  if (!(s.lsq_rank_tolerance > 0 && s.lsq_rank_tolerance < 1))
    bad("lsq_rank_tolerance", s.lsq_rank_tolerance, "in (0, 1)");
  if (!(s.roughness_min_step > 0)) bad("roughness_min_step", s.roughness_min_step, "> 0");
  if (!(s.roughness_max_step >= s.roughness_min_step))
    bad("roughness_max_step", s.roughness_max_step, ">= roughness_min_step");
  if (s.roughness_steps_per_decade < 1) bad("roughness_steps_per_decade", s.roughness_steps_per_decade, ">= 1");
}

}  // namespace pdw::analysis
