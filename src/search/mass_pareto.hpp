#pragma once
// The paper's future work, "the efficient mass distribution": which of the genes' mass
// distributions (the thigh's and shank's densities and dimensions, the foot sphere: the 11 genes of
// section 5.1, θ and the push as the start) gives the lowest cost of transport with a stable gait,
// found as a Pareto front by pagmo2's NSGA-II in the exact planar model (src/kneed).
//
// A genome is scored in the exact model at a fixed slope: the walk from its own start (equation 1;
// from rest when push_max is 0) must settle onto an orbit of some period k <= max_period (the
// stability score's rule, evolve/walk_period.hpp), which Newton finds with its exact Jacobian.
// Objective 2 is that orbit's max |λ|.  Objective 1 is a cost of transport (energy lost over the
// orbit's k steps / (m g distance)).  On a steady passive gait that cost is sin γ whatever the
// masses (the impacts dissipate exactly the potential energy the slope gives: analysis/
// energetics.hpp), so at the fixed slope it cannot be lowered (Cost::at_slope, kept to show it);
// what a mass distribution changes is how low a slope its gait still walks stably on, and so the
// lowest cost of transport it can walk with: Cost::lowest_slope (the default) follows the orbit
// down the slope while it stays stable (near_zero_slope.hpp) and scores the cost there.  Scored
// as sin γ of that slope; the measured energy ratios (cost_of_transport, lowest_cost_of_transport)
// are kept beside it and agree with it to ~1e-12, so the ranking is not made by integration noise.
//
// A genome that falls, or whose walk does not settle on an orbit, gets both objectives a penalty
// above every feasible one (a ladder: the fewer steps walked, the higher), so NSGA-II, which has
// no constraints, ranks it behind every walker with a gait.  Same settings and seed ⇒ the same
// front, bit for bit, on any number of threads (each batch's evaluations land in their own slots).

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "model/walker.hpp"
#include "search/near_zero_slope.hpp"

namespace pdw::search {

enum class Cost { lowest_slope, at_slope };
const char* to_string(Cost cost);  // "lowest_slope", "at_slope"
Cost parse_cost(const std::string& text);  // throws std::invalid_argument naming the text

struct MassParetoSettings {
  double slope = 0.1;           // [rad] the slope the gait is scored at
  double gravity = 0.5099;      // the paper's |g|
  double theta_max = 0.6;       // θ's upper bound (the paper's 0.3 widened, as the configs do)
  double push_max = 0.6;        // the push's upper bound [rad per time unit]; 0: from rest (no push gene)
  int walk_steps = 100;         // strides of the walk from the start
  int max_period = 8;           // the longest gait period looked for
  double settle_tolerance = 1e-4;  // the walk's end to its orbit (nearest phase), as the stability score's
  Cost cost = Cost::lowest_slope;
  // Cost::lowest_slope: down the slope while stable, in steps of 0.0025 (a slope interval where the
  // stride fails, narrower than the step, would be stepped over: at 0.01 one walker's gait at 0.1 was
  // joined to another orbit below a gap 0.0901-0.0946 where its stance knee lifts the foot off).
  LowEndSettings low_end{0.0025, 1e-3, 0.0, true, {}};
  // Generation 0: these walkers' genomes (their slopes ignored, genes clamped into the bounds),
  // then mutated clones of them in turn (each gene + a normal deviate of clone_sigma × its range,
  // clamped), as pdw evolve's seeding; without walkers, uniform in the bounds (pagmo's).
  std::vector<Walker> start_from;
  double clone_sigma = 0.05;
  int population = 24;          // NSGA-II's (a multiple of 4, at least 8)
  int generations = 30;
  std::uint64_t seed = 1;
  int threads = 1;              // 0: every core
};

// Throws std::invalid_argument naming the setting, its value and what was expected.
void check(const MassParetoSettings& settings);

// The genome's genes: the 11 of section 5.1 in gene_table's order, then the push (when push_max > 0).
std::size_t genome_size(const MassParetoSettings& settings);
std::vector<double> lower_bounds(const MassParetoSettings& settings);
std::vector<double> upper_bounds(const MassParetoSettings& settings);
Walker walker_of(const std::vector<double>& genome, const MassParetoSettings& settings);
std::vector<double> genome_of(const Walker& walker, const MassParetoSettings& settings);  // clamped into the bounds

// Generation 0 from settings.start_from (empty without walkers), deterministic by settings.seed.
std::vector<std::vector<double>> seeded_population(const MassParetoSettings& settings);

// Where the mass sits, from the exact model's mechanism.
struct MassDistribution {
  double total_mass = 0.0;
  double thigh_mass = 0.0, shank_mass = 0.0;   // one leg's (the shank with its foot)
  double thigh_share = 0.0;                    // thigh / (thigh + shank)
  double leg_com = 0.0;                        // the leg's centre of mass below the hip, / leg length
  double leg_length = 0.0;
};

struct MassPoint {
  std::vector<double> genome;
  bool feasible = false;       // walks onto an orbit (stable: it settles) at the slope
  std::string failure;         // why not ("" when feasible)
  int steps = 0;               // of the walk from the start
  int period = 0;
  double max_multiplier = std::numeric_limits<double>::quiet_NaN();     // at the slope
  double cost_of_transport = std::numeric_limits<double>::quiet_NaN();  // at the slope, over the orbit
  double speed = std::numeric_limits<double>::quiet_NaN();              // distance / time over the orbit
  double lowest_slope = std::numeric_limits<double>::quiet_NaN();       // Cost::lowest_slope: the stable end
  double lowest_cost_of_transport = std::numeric_limits<double>::quiet_NaN();
  MassDistribution mass;
  std::array<double, 2> objectives{};  // minimised: the cost (as settings.cost), max |λ|
};

MassPoint evaluate_mass_point(const std::vector<double>& genome, const MassParetoSettings& settings);

struct MassParetoResult {
  std::vector<MassPoint> evaluations;  // every genome evaluated, in NSGA-II's order
  std::vector<std::size_t> population; // the last generation (indices into evaluations)
  std::vector<std::size_t> front;      // the non-dominated feasible evaluations, by objective 1 up
  int generations = 0;
};

// Called after the initial population and after each generation with (generation, evaluations so far).
using MassParetoProgress = std::function<void(int generation, std::size_t evaluations)>;

MassParetoResult mass_pareto(const MassParetoSettings& settings, const MassParetoProgress& progress = {});

// The indices of `points` not dominated by another (both objectives minimised; of equal points the
// first), sorted by objective 1 then 2.
std::vector<std::size_t> non_dominated(const std::vector<std::array<double, 2>>& points);

}  // namespace pdw::search
