#include "search/mass_pareto.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "analysis/periodic_orbit.hpp"
#include "core/number_text.hpp"
#include "core/thread_pool.hpp"
#include "evolve/kneed_walk.hpp"
#include "evolve/walk_period.hpp"
#include "evolve/walker_sweep.hpp"
#include "kneed/from_genes.hpp"

namespace pdw::search {
namespace {

void require(bool ok, const std::string& what, double value, const std::string& expected) {
  if (!ok) throw std::invalid_argument("mass pareto: " + what + " = " + significant_text(value, 6) + ", expected " + expected);
}

// Penalties: above any feasible objective (a cost of transport < 1, max |λ| < 1), the fewer steps
// walked the higher; a walk that completes but settles on no orbit just above 2.
constexpr double fell_penalty = 10.0, unsettled_penalty = 2.0;

MassDistribution distribution_of(const kneed::Mechanism& m) {
  MassDistribution d;
  d.total_mass = m.total_mass();
  d.thigh_mass = m.thigh.mass;
  d.shank_mass = m.shank.mass;
  d.thigh_share = m.thigh.mass / (m.thigh.mass + m.shank.mass);
  d.leg_length = m.leg_length();
  d.leg_com = (m.thigh.mass * m.thigh.com_along + m.shank.mass * (m.thigh.length + m.shank.com_along)) /
              ((m.thigh.mass + m.shank.mass) * d.leg_length);
  return d;
}

analysis::PeriodicOrbit exact_orbit(const evolve::KneedWalker& k, const Eigen::VectorXd& guess, int period) {
  const analysis::StrideMap map = evolve::kneed_section_map(k), jacobian = evolve::kneed_section_jacobian(k);
  return analysis::periodic_orbit(map, guess, period, analysis::AnalysisSettings{}, &jacobian);
}

double cost_of(double energy_lost, double length, const kneed::Mechanism& m) {
  return energy_lost / (m.total_mass() * m.gravity * length);
}

// The genome's evaluation; the objectives are set by the caller from what it found.
void walk_and_orbit(MassPoint& p, const MassParetoSettings& settings) {
  const Walker w = walker_of(p.genome, settings);
  evolve::KneedWalker k;
  k.mechanism = kneed::mechanism_from_walker(w);
  p.mass = distribution_of(k.mechanism);
  try {
    k.start = {kneed::initial_state(w), false};
  } catch (const std::invalid_argument& e) {
    p.failure = std::string("the exact model cannot start this walker: ") + e.what();
    return;
  }
  const analysis::GaitSeries walk = evolve::kneed_gait_series(k, settings.walk_steps);
  p.steps = walk.steps();
  if (walk.fell) {
    p.failure = "the walk from the start ended after " + std::to_string(p.steps) + " steps (" + walk.failure + ")";
    return;
  }
  analysis::PeriodicOrbit found;
  int period = 0;
  for (int k_try : evolve::walk_periods(walk, settings.max_period, settings.settle_tolerance)) {
    found = exact_orbit(k, walk.sections.back(), k_try);
    if (!found.newton.converged) continue;
    period = evolve::reduced_period(analysis::orbit_points(evolve::kneed_section_map(k), found.newton.fixed_point, k_try), k_try,
                                    analysis::AnalysisSettings{}.periodicity_tolerance);
    if (period != k_try) found = exact_orbit(k, found.newton.fixed_point, period);
    break;
  }
  const analysis::FixedPointResult& orbit = found.newton;
  if (!orbit.converged) {
    p.failure = "no orbit of the walk's period: " + orbit.failure;
    return;
  }
  const double end_distance = analysis::distance_to_nearest(
      walk.sections.back(), analysis::orbit_points(evolve::kneed_section_map(k), orbit.fixed_point, period));
  if (!(end_distance <= settings.settle_tolerance)) {
    p.failure = "the walk does not settle on its period-" + std::to_string(period) + " orbit: it ends " +
                significant_text(end_distance, 3) + " from it";
    return;
  }
  const analysis::FloquetMultipliers& m = found.multipliers;
  if (!m.ok || !(m.max_modulus < 1.0)) {
    p.failure = m.ok ? "unstable orbit: max |λ| " + significant_text(m.max_modulus, 4) : "multipliers: " + m.failure;
    return;
  }
  p.period = period;
  p.max_multiplier = m.max_modulus;
  p.cost_of_transport = cost_of(orbit.cycle_energy_lost, orbit.cycle_length, k.mechanism);
  p.speed = orbit.cycle_length / orbit.cycle_time;
  p.feasible = true;
  if (settings.cost != Cost::lowest_slope) return;
  LowEndSettings low = settings.low_end;
  low.stable_only = true;
  const LowEnd end = low_end_of_branch(evolve::kneed_stride_map_family(k), settings.slope, orbit.fixed_point, period, low);
  p.lowest_slope = end.slope;
  kneed::Mechanism at_end = k.mechanism;
  at_end.slope = end.slope;
  p.lowest_cost_of_transport = cost_of(end.cycle_energy_lost, end.cycle_length, at_end);
  if (!std::isfinite(p.lowest_cost_of_transport)) {
    p.feasible = false;
    p.failure = "no cost of transport at the lowest stable slope " + significant_text(end.slope, 6);
  }
}

// NSGA-II's problem: the genome's two objectives.  Evaluations go through the batch evaluator.
struct MassProblem {
  MassParetoSettings settings;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const MassPoint p = evaluate_mass_point(x, settings);
    return {p.objectives[0], p.objectives[1]};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower_bounds(settings), upper_bounds(settings)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  std::string get_name() const { return "pdw mass distribution (exact model)"; }
};

// Evaluates each batch on pdw's thread pool, every genome into its own slot, and keeps every point
// in the order the batches came (so the archive, like the front, does not depend on the threads).
struct ArchivingBatch {
  std::shared_ptr<ThreadPool> pool;
  std::shared_ptr<std::vector<MassPoint>> archive;
  MassParetoSettings settings;
  pagmo::vector_double operator()(const pagmo::problem& problem, const pagmo::vector_double& dvs) const {
    const std::size_t n = problem.get_nx(), count = dvs.size() / n;
    std::vector<MassPoint> points(count);
    pool->run(count, [&](std::size_t i) {
      points[i] = evaluate_mass_point(std::vector<double>(dvs.begin() + i * n, dvs.begin() + (i + 1) * n), settings);
    });
    pagmo::vector_double f;
    for (const MassPoint& p : points) f.insert(f.end(), p.objectives.begin(), p.objectives.end());
    archive->insert(archive->end(), points.begin(), points.end());
    return f;
  }
  std::string get_name() const { return "pdw thread pool"; }
};

}  // namespace

const char* to_string(Cost cost) { return cost == Cost::lowest_slope ? "lowest_slope" : "at_slope"; }

Cost parse_cost(const std::string& text) {
  if (text == "lowest_slope") return Cost::lowest_slope;
  if (text == "at_slope") return Cost::at_slope;
  throw std::invalid_argument("cost '" + text + "': expected lowest_slope or at_slope");
}

void check(const MassParetoSettings& s) {
  require(s.slope > 0.0 && s.slope < 0.5, "slope", s.slope, "in (0, 0.5) rad");
  require(s.gravity > 0.0, "gravity", s.gravity, "> 0");
  require(s.theta_max > gene_table[10].lo && s.theta_max <= 1.0, "theta_max", s.theta_max, "in (0, 1] rad");
  require(s.push_max >= 0.0 && s.push_max <= push_gene.hi, "push_max", s.push_max, "in [0, 0.6] rad per time unit");
  require(s.walk_steps >= 20, "walk_steps", s.walk_steps, ">= 20 (two cycles of period 8 and a transient)");
  require(s.max_period >= 1 && s.max_period <= 16, "max_period", s.max_period, "in [1, 16]");
  require(s.settle_tolerance > 0.0, "settle_tolerance", s.settle_tolerance, "> 0");
  require(s.population >= 8 && s.population % 4 == 0, "population", s.population, "a multiple of 4, at least 8 (NSGA-II's)");
  require(s.generations >= 0, "generations", s.generations, ">= 0");
  require(s.clone_sigma >= 0.0, "clone_sigma", s.clone_sigma, ">= 0");
  require(s.threads >= 0, "threads", s.threads, ">= 0");
  require(s.low_end.step > 0.0 && s.low_end.step < s.slope, "low-end step", s.low_end.step, "in (0, slope)");
  require(s.low_end.tolerance > 0.0 && s.low_end.tolerance <= s.low_end.step, "low-end tolerance", s.low_end.tolerance,
          "in (0, low-end step]");
}

std::size_t genome_size(const MassParetoSettings& s) { return gene_count + (s.push_max > 0.0 ? 1 : 0); }

std::vector<double> lower_bounds(const MassParetoSettings& s) {
  std::vector<double> lo;
  for (const GeneInfo& g : gene_table) lo.push_back(g.lo);
  if (s.push_max > 0.0) lo.push_back(push_gene.lo);
  return lo;
}

std::vector<double> upper_bounds(const MassParetoSettings& s) {
  std::vector<double> hi;
  for (const GeneInfo& g : gene_table) hi.push_back(g.hi);
  hi[10] = s.theta_max;
  if (s.push_max > 0.0) hi.push_back(s.push_max);
  return hi;
}

Walker walker_of(const std::vector<double>& genome, const MassParetoSettings& s) {
  if (genome.size() != genome_size(s))
    throw std::invalid_argument("mass pareto: a genome of " + std::to_string(genome.size()) + " genes, expected " +
                                std::to_string(genome_size(s)));
  Walker w;
  std::array<double, gene_count> a{};
  std::copy_n(genome.begin(), gene_count, a.begin());
  w.genes = genes_from_array(a);
  w.slope = s.slope;
  w.gravity = s.gravity;
  w.options.initial_push = s.push_max > 0.0 ? genome[gene_count] : 0.0;
  return w;
}

std::vector<double> genome_of(const Walker& w, const MassParetoSettings& s) {
  const std::array<double, gene_count> a = to_array(w.genes);
  std::vector<double> x(a.begin(), a.end());
  if (s.push_max > 0.0) x.push_back(w.options.initial_push);
  const auto lo = lower_bounds(s), hi = upper_bounds(s);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

std::vector<std::vector<double>> seeded_population(const MassParetoSettings& s) {
  std::vector<std::vector<double>> pop;
  if (s.start_from.empty()) return pop;
  const auto lo = lower_bounds(s), hi = upper_bounds(s);
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < s.population; ++i) {
    std::vector<double> x = genome_of(s.start_from[static_cast<std::size_t>(i) % s.start_from.size()], s);
    if (i >= static_cast<int>(s.start_from.size()))
      for (std::size_t g = 0; g < x.size(); ++g)
        x[g] = std::clamp(x[g] + s.clone_sigma * (hi[g] - lo[g]) * normal(rng), lo[g], hi[g]);
    pop.push_back(std::move(x));
  }
  return pop;
}

MassPoint evaluate_mass_point(const std::vector<double>& genome, const MassParetoSettings& settings) {
  MassPoint p;
  p.genome = genome;
  walk_and_orbit(p, settings);
  if (p.feasible) {
    // A steady gait's cost of transport is sin γ of its slope (the measured energy ratios, kept in
    // the point, agree to ~1e-12): scored as sin γ, so that integration noise in the energy does not
    // rank walkers whose gaits end at the same slope (their max |λ| does).
    p.objectives = {std::sin(settings.cost == Cost::lowest_slope ? p.lowest_slope : settings.slope), p.max_multiplier};
  } else {
    const double penalty = p.steps < settings.walk_steps
                               ? fell_penalty + 1.0 - static_cast<double>(p.steps) / settings.walk_steps
                               : unsettled_penalty;
    p.objectives = {penalty, penalty};
  }
  return p;
}

std::vector<std::size_t> non_dominated(const std::vector<std::array<double, 2>>& points) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  // Sorted by objective 1 (then 2): a point is on the front when its objective 2 is below every
  // earlier point's.
  std::vector<std::size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : order)
    if (points[i][1] < best) {
      front.push_back(i);
      best = points[i][1];
    }
  return front;
}

MassParetoResult mass_pareto(const MassParetoSettings& settings, const MassParetoProgress& progress) {
  check(settings);
  auto archive = std::make_shared<std::vector<MassPoint>>();
  ArchivingBatch batch{std::make_shared<ThreadPool>(static_cast<std::size_t>(settings.threads)), archive, settings};
  const pagmo::problem problem{MassProblem{settings}};
  const pagmo::bfe bfe{batch};
  // pagmo's seeds are 32-bit; the population's and the algorithm's differ.
  const auto seed = static_cast<unsigned>(settings.seed & 0xffffffffu);
  pagmo::population pop = [&] {
    const auto seeded = seeded_population(settings);
    if (seeded.empty()) return pagmo::population{problem, bfe, static_cast<pagmo::population::size_type>(settings.population), seed};
    pagmo::population p{problem, 0u, seed};
    pagmo::vector_double dvs;
    for (const auto& x : seeded) dvs.insert(dvs.end(), x.begin(), x.end());
    const pagmo::vector_double f = batch(problem, dvs);
    for (std::size_t i = 0; i < seeded.size(); ++i) p.push_back(seeded[i], {f[2 * i], f[2 * i + 1]});
    return p;
  }();
  if (progress) progress(0, archive->size());
  pagmo::nsga2 algorithm{1u, 0.95, 10.0, 0.01, 50.0, seed + 1u};
  algorithm.set_bfe(bfe);
  MassParetoResult r;
  for (int g = 1; g <= settings.generations; ++g) {
    pop = algorithm.evolve(pop);
    r.generations = g;
    if (progress) progress(g, archive->size());
  }
  r.evaluations = *archive;
  // The last generation, found in the archive by genome (its newest evaluation of it).
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const auto& x = pop.get_x()[i];
    for (std::size_t j = r.evaluations.size(); j-- > 0;)
      if (r.evaluations[j].genome == x) {
        r.population.push_back(j);
        break;
      }
  }
  std::vector<std::array<double, 2>> feasible;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i)
    if (r.evaluations[i].feasible) {
      feasible.push_back(r.evaluations[i].objectives);
      index.push_back(i);
    }
  for (std::size_t i : non_dominated(feasible)) r.front.push_back(index[i]);
  return r;
}

}  // namespace pdw::search
