#include "analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace pdw::analysis {
namespace {

Eigen::VectorXd slope_axis(Eigen::Index n, double sign) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n + 1);
  e(n) = sign;
  return e;
}

std::string at_slope(const std::string& what, double slope) {
  std::ostringstream s;
  s << what << " " << slope;
  return s.str();
}

// How far a period-2k orbit is from being a period-k one: |P^k(x) - x|_inf.
double doubling_amplitude(const OrbitPoint& p, int k) {
  return (p.orbit[static_cast<std::size_t>(k)] - p.x).lpNorm<Eigen::Infinity>();
}

double merge_threshold(const SweepSettings& s) {
  return std::max(1e-6, 10.0 * s.continuation.corrector.analysis.newton_tolerance);
}

// "towards lower slopes: ", or where the segment turned back in slope on the way, "towards lower
// slopes, turning back at slope 0.181132: " (so an end at a higher slope than the start reads right).
std::string heading(const char* way, const BranchSegment& seg) {
  std::string text = std::string("towards ") + way + " slopes";
  const auto& p = seg.points;
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if ((p[i].slope - p[i - 1].slope) * (p[i + 1].slope - p[i].slope) < 0.0)
      text += at_slope(", turning back at slope", p[i].slope);
  return text + ": ";
}

// A branch both ways from a point (the period-1 orbit at the start, or an orbit found from the
// free walk), joined into one segment in the order of increasing slope at the start (the down
// part reversed, its tangents turned round).  Empty when the point has no tangent.
BranchSegment two_way_branch(const StrideMapFamily& family, const OrbitPoint& start, const SweepSettings& s,
                             std::vector<std::string>& ends) {
  const auto n = start.x.size();
  const Eigen::VectorXd up_tangent = branch_tangent(start, slope_axis(n, 1.0));
  if (up_tangent.size() == 0) return {};
  BranchSegment down = trace_branch(family, start, -up_tangent, s.continuation);
  BranchSegment up = trace_branch(family, start, up_tangent, s.continuation);
  BranchSegment joined;
  for (std::size_t i = down.points.size(); i-- > 1;) {
    joined.points.push_back(std::move(down.points[i]));
    joined.tangents.push_back(-down.tangents[i]);
  }
  joined.points.insert(joined.points.end(), up.points.begin(), up.points.end());
  joined.tangents.insert(joined.tangents.end(), up.tangents.begin(), up.tangents.end());
  joined.strides = down.strides + up.strides;
  ends = {heading("lower", down) + down.end, heading("higher", up) + up.end};
  return joined;
}

struct Switched {
  bool ok = false;
  Branch branch;
  BranchSegment traced;  // without the birth point (the test functions are degenerate there)
  double merged_at = NAN;
  int side = 0;          // the new orbit lies at higher (+1) or lower (-1) slopes than the flip
  std::string failure;
};

// The period-2k branch born at a flip of a period-k branch: its first point is found on the
// hyperplane at distance d from the flip along the -1 eigenvector v (for small d the new orbit
// lies there, and the old one does not), trying a few d; then it is traced onwards, away from the
// flip.  Each step may change the doubled orbit's amplitude
// |P^k(x) - x| by at most a factor of 4: the parent orbit is a fixed point of P^2k too, and a step
// much longer than the amplitude lands on it (the hyperplane crosses the parent branch), which
// would read as the new orbit "merging back" far from any flip.
Switched switch_at_flip(const StrideMapFamily& family, const Bifurcation& flip, const SweepSettings& s) {
  Switched out;
  const int k = flip.period_before, k2 = 2 * k;
  const auto n = flip.point.x.size();
  if (flip.eigenvector.size() != n) {
    out.failure = "no real eigenvector for the multiplier at -1";
    return out;
  }
  Eigen::VectorXd direction = Eigen::VectorXd::Zero(n + 1);
  direction.head(n) = flip.eigenvector.normalized();
  const Eigen::VectorXd birth = flip.point.y();
  const double threshold = merge_threshold(s);
  CorrectorResult first;
  int strides = 0;
  double distance = 0.0;
  for (double d : {3e-3, 1e-3, 1e-2, 3e-4, 3e-2, 1e-4}) {
    distance = d * std::max(1.0, flip.point.x.lpNorm<Eigen::Infinity>());
    first = correct_orbit(family, k2, birth + distance * direction, direction, s.continuation.corrector);
    strides += first.strides;
    if (first.ok && doubling_amplitude(first.point, k) > std::max(0.1 * distance, 10 * threshold)) break;
    if (first.ok) first = {false, {}, 0, "converged back onto the period-" + std::to_string(k) + " orbit"};
  }
  if (!first.ok) {
    out.failure = "no period-" + std::to_string(k2) + " orbit next to the flip: " + first.failure;
    return out;
  }
  const Eigen::VectorXd tangent = branch_tangent(first.point, direction);
  if (tangent.size() == 0) {
    out.failure = "singular bordered matrix at the first period-" + std::to_string(k2) + " point";
    return out;
  }
  double merged = NAN;
  TraceRules rules;
  rules.stop = [&](const OrbitPoint& p) -> std::string {
    if (doubling_amplitude(p, k) > threshold) return {};
    merged = p.slope;
    return at_slope("merged back into the period-" + std::to_string(k) + " orbit at slope", p.slope);
  };
  rules.refuse = [&](const OrbitPoint& from, const OrbitPoint& to) -> std::string {
    const double a = doubling_amplitude(from, k), b = doubling_amplitude(to, k);
    if (b >= 0.25 * a && b <= 4.0 * a) return {};
    std::ostringstream why;
    why << "the step changed the period-" << k2 << " orbit's amplitude |P^" << k << "(x) - x| from " << a << " to "
        << b << " (more than a factor of 4: it left the branch)";
    return why.str();
  };
  out.traced = trace_branch(family, first.point, tangent, s.continuation, rules);
  out.side = first.point.slope > flip.slope ? 1 : -1;
  out.traced.strides += strides;
  // The birth point as a period-2k point: the flip orbit walked twice round.
  OrbitPoint born = flip.point;
  born.period = k2;
  born.orbit.insert(born.orbit.end(), flip.point.orbit.begin(), flip.point.orbit.end());
  born.step_periods.insert(born.step_periods.end(), flip.point.step_periods.begin(), flip.point.step_periods.end());
  born.jacobian = flip.point.jacobian * flip.point.jacobian;
  born.slope_derivative = flip.point.jacobian * flip.point.slope_derivative + flip.point.slope_derivative;
  born.multipliers = floquet_multipliers(born.jacobian, s.continuation.corrector.analysis);
  out.branch.period = k2;
  out.branch.points.push_back(std::move(born));
  out.branch.points.insert(out.branch.points.end(), out.traced.points.begin(), out.traced.points.end());
  out.branch.ends = {out.traced.end};
  out.branch.strides = out.traced.strides;
  out.merged_at = merged;
  out.ok = true;
  return out;
}

// "born at the flip of branch 0 (period 1) at slope 0.0150884; it lies at higher slopes, where the
// period-1 multiplier is past -1 (a supercritical flip)".
std::string flip_origin(int parent, const Bifurcation& flip, int side) {
  const std::string k = std::to_string(flip.period_before);
  std::string text = at_slope("born at the flip of branch " + std::to_string(parent) + " (period " + k + ") at slope",
                              flip.slope) +
                     "; it lies at " + (side > 0 ? "higher" : "lower") + " slopes, where the period-" + k + " ";
  if (flip.past_side == 0) return text + "multiplier's side of -1 is not known";
  return text + (side == flip.past_side ? "multiplier is past -1 (a supercritical flip)"
                                        : "orbit is still stable (a subcritical flip)");
}

// The branches of a sweep as they are found: each new branch's bifurcations are searched, and
// each flip gives the next branch, until none is left (or max_branches).
class BranchFollower {
 public:
  BranchFollower(const StrideMapFamily& family, const SweepSettings& s, SweepResult& result)
      : family_(family), s_(s), result_(result) {}

  // Adds a branch whose segment (`seg`) holds all its points, and follows what it gives birth to.
  int add(Branch branch, BranchSegment seg) {
    result_.branches.push_back(std::move(branch));
    const int index = static_cast<int>(result_.branches.size()) - 1;
    pending_.emplace_back(index, std::move(seg));
    follow();
    return index;
  }

 private:
  void follow() {
    while (!pending_.empty()) {
      auto [index, seg] = std::move(pending_.front());
      pending_.pop_front();
      // A doubled branch's birth point is not in its traced segment.
      const int offset = static_cast<int>(result_.branches[index].points.size() - seg.points.size());
      BifurcationSearch search = find_bifurcations(family_, seg, s_.continuation.corrector, s_.slope_tolerance);
      result_.strides += search.strides + seg.strides;
      for (auto& f : search.failures) result_.notes.push_back("branch " + std::to_string(index) + ": " + f);
      for (Bifurcation& bif : search.found) {
        bif.branch = index;
        bif.after_point += offset;
        if (bif.kind == BifurcationKind::flip) switch_branch(index, bif);
        result_.bifurcations.push_back(std::move(bif));
      }
    }
    std::stable_sort(result_.bifurcations.begin(), result_.bifurcations.end(),
                     [](const Bifurcation& a, const Bifurcation& b) { return a.slope < b.slope; });
  }

  void switch_branch(int index, const Bifurcation& bif) {
    const bool doubled_here = std::any_of(merges_.begin(), merges_.end(), [&](const auto& m) {
      return m.first == bif.period_after && std::abs(m.second - bif.slope) < 1e-4;
    });
    if (bif.period_after > s_.max_period || doubled_here) return;
    if (static_cast<int>(result_.branches.size()) >= s_.max_branches) {
      result_.notes.push_back(at_slope("max_branches reached: the flip at slope", bif.slope) + " not followed");
      return;
    }
    Switched sw = switch_at_flip(family_, bif, s_);
    if (!sw.ok) {
      result_.notes.push_back(at_slope("flip at slope", bif.slope) + ": " + sw.failure);
      return;
    }
    sw.branch.parent = index;
    sw.branch.origin = flip_origin(index, bif, sw.side);
    if (!std::isnan(sw.merged_at)) merges_.emplace_back(sw.branch.period, sw.merged_at);
    result_.branches.push_back(std::move(sw.branch));
    pending_.emplace_back(static_cast<int>(result_.branches.size()) - 1, std::move(sw.traced));
  }

  const StrideMapFamily& family_;
  const SweepSettings& s_;
  SweepResult& result_;
  std::deque<std::pair<int, BranchSegment>> pending_;  // branches whose bifurcations are still to find
  std::vector<std::pair<int, double>> merges_;  // (period, slope) where a doubled branch rejoined its parent
};

Branch branch_of(const BranchSegment& seg, int period, std::string origin, std::vector<std::string> ends) {
  Branch b;
  b.period = period;
  b.points = seg.points;
  b.origin = std::move(origin);
  b.ends = std::move(ends);
  b.strides = seg.strides;
  return b;
}

// The orbit the free walk settled onto at sample `a`, by Newton on P^p at its slope from its last
// section, continued both ways as a new branch.  Returns why not, or "" when a branch was added.
std::string seed_from_walk(const StrideMapFamily& family, const SweepSettings& s, const AttractorSample& a,
                           SweepResult& result, BranchFollower& follower) {
  const int p = a.period;
  CorrectorSettings newton = s.continuation.corrector;
  newton.max_iterations = std::max(newton.max_iterations, newton.analysis.newton_max_iterations);
  const Eigen::VectorXd& x = a.sections.back();
  CorrectorResult c = correct_orbit(family, p, stack_state(x, a.slope), slope_axis(x.size(), 1.0), newton);
  result.strides += c.strides;
  std::ostringstream why;
  why << "Newton on P^" << p << " from the free walk at slope " << a.slope;
  if (!c.ok) return why.str() + " failed: " + c.failure;
  if (!(c.point.multipliers.ok && c.point.multipliers.stable)) {
    why << " found a period-" << p << " orbit with max |lambda| " << c.point.multipliers.max_modulus
        << ", not stable: the walk had not settled, or the multipliers are not those of the walk";
    return why.str();
  }
  if (static_cast<int>(result.branches.size()) >= s.max_branches) return "max_branches reached";
  std::vector<std::string> ends;
  BranchSegment seg = two_way_branch(family, c.point, s, ends);
  if (seg.points.empty()) return why.str() + ": the orbit found has no branch tangent (singular bordered matrix)";
  Branch branch = branch_of(seg, p,
                            at_slope("period-" + std::to_string(p) + " orbit the free walk settled onto at slope",
                                     a.slope) + ", found by Newton from the walk and continued both ways",
                            std::move(ends));
  follower.add(std::move(branch), std::move(seg));
  return {};
}

// Each stretch of slopes where the free walk has a period no stable branch has is looked for
// from the walk itself (at its first, middle and last slope, until one covers the stretch); what
// stays unresolved says why.
void reconcile(const StrideMapFamily& family, const SweepSettings& s, SweepResult& result, BranchFollower& follower) {
  result.disagreements = find_disagreements(result.branches, *result.brute_force, s.max_period);
  const std::size_t first_new = result.branches.size();
  for (Disagreement& d : result.disagreements) {
    if (covered(result.branches, *result.brute_force, d)) {  // by a branch found for an earlier stretch
      for (std::size_t b = first_new; b < result.branches.size() && !d.resolved(); ++b)
        if (result.branches[b].period == d.period && stable_at(result.branches[b], d.from)) d.resolved_by = static_cast<int>(b);
      if (!d.resolved()) d.resolved_by = static_cast<int>(first_new);  // covered by several of them together
      d.detail = "covered by branch " + std::to_string(d.resolved_by) + ", found for an earlier stretch";
      continue;
    }
    std::vector<const AttractorSample*> stretch;
    for (const AttractorSample& a : result.brute_force->samples)
      if (a.slope >= d.from && a.slope <= d.to && a.period == d.period) stretch.push_back(&a);
    std::vector<std::size_t> seeds = {0, stretch.size() / 2, stretch.size() - 1};
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    std::vector<std::string> tried;
    for (std::size_t at : seeds) {
      const std::size_t before = result.branches.size();
      const std::string why = seed_from_walk(family, s, *stretch[at], result, follower);
      if (why.empty() && covered(result.branches, *result.brute_force, d)) {
        d.resolved_by = static_cast<int>(before);
        d.detail = "resolved: " + at_slope("branch " + std::to_string(before) + ", found from the free walk at slope",
                                           stretch[at]->slope) + ", covers it";
        break;
      }
      tried.push_back(why.empty() ? at_slope("the branch found from the walk at slope", stretch[at]->slope) +
                                        " does not cover the whole stretch"
                                  : why);
    }
    if (!d.resolved()) {
      d.detail = "not resolved: ";
      for (std::size_t i = 0; i < tried.size(); ++i) d.detail += (i ? "; " : "") + tried[i];
    }
  }
}

}  // namespace

void validate(const SweepSettings& s) {
  validate(s.continuation);
  if (!(s.slope_tolerance > 0)) throw std::invalid_argument("sweep settings: slope_tolerance must be > 0");
  if (s.max_period < 1 || s.max_period > 64)
    throw std::invalid_argument("sweep settings: max_period = " + std::to_string(s.max_period) + ", expected 1..64");
  if (s.max_branches < 1) throw std::invalid_argument("sweep settings: max_branches must be >= 1");
  validate(s.brute);
}

OrbitPoint period_one_orbit(const StrideMapFamily& family, double slope, const Eigen::VectorXd& guess,
                            const CorrectorSettings& settings, int* strides) {
  CorrectorSettings newton = settings;
  newton.max_iterations = std::max(settings.max_iterations, settings.analysis.newton_max_iterations);
  const auto n = guess.size();
  CorrectorResult r = correct_orbit(family, 1, stack_state(guess, slope), slope_axis(n, 1.0), newton);
  if (strides) *strides += r.strides;
  if (!r.ok) throw NoOrbitAtStart(at_slope("no period-1 orbit found at slope", slope) + ": " + r.failure);
  return std::move(r.point);
}

SweepResult sweep_slopes(const StrideMapFamily& family, const std::vector<double>& slopes, const SweepStart& start,
                         const SweepSettings& settings_in) {
  if (slopes.empty()) throw std::invalid_argument("sweep: no slopes");
  if (!std::is_sorted(slopes.begin(), slopes.end())) throw std::invalid_argument("sweep: slopes must ascend");
  SweepSettings s = settings_in;
  s.continuation.slope_min = slopes.front();
  s.continuation.slope_max = slopes.back();
  validate(s);
  if (!(start.slope >= slopes.front() && start.slope <= slopes.back()))
    throw std::invalid_argument(at_slope("sweep: the start slope", start.slope) + " lies outside the slopes");
  SweepResult result;
  BranchFollower follower(family, s, result);

  if (s.follow_branches) {
    const OrbitPoint first = period_one_orbit(family, start.slope, start.orbit_guess, s.continuation.corrector,
                                              &result.strides);
    std::vector<std::string> ends;
    BranchSegment seg = two_way_branch(family, first, s, ends);
    if (seg.points.empty()) throw NoOrbitAtStart(at_slope("period-1 orbit has no branch tangent at slope", start.slope));
    Branch branch = branch_of(seg, 1, at_slope("period-1 orbit solved for at slope", start.slope) + ", continued both ways",
                              std::move(ends));
    follower.add(std::move(branch), std::move(seg));
  }

  if (s.brute_force) {
    if (start.walk_start.size() > 0) {
      result.brute_force = brute_force_diagram(family, slopes, start.walk_start, s.brute);
    } else {
      // No walk at the first slope: walk from the start slope up, from the walk settled there.
      const std::vector<double> upper(std::lower_bound(slopes.begin(), slopes.end(), start.slope), slopes.end());
      result.notes.push_back(at_slope("the brute-force walk covers the slopes from the start slope", start.slope) +
                             " up (" + (start.walk_failure.empty() ? std::string("no walk at the first slope")
                                                                   : start.walk_failure) + ")");
      result.brute_force = brute_force_diagram(family, upper, start.orbit_guess, s.brute);
    }
    result.strides += result.brute_force->strides;
  }
  if (s.follow_branches && s.brute_force) reconcile(family, s, result, follower);
  return result;
}

}  // namespace pdw::analysis
