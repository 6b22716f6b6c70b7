#include "sim/walker_sim.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "model/initial_pose.hpp"
#include "sim/ode/ode_library.hpp"
#include "sim/ode/ode_world.hpp"
#include "sim/ode/walker_bodies.hpp"

namespace pdw {
namespace {

// A foot counts as lifted once its lowest point clears the ground by this much; below it a foot
// that was down stays down (a resting contact holds its depth near 0 from both sides, ~1e-8).
constexpr double foot_clearance = 1e-5;
// A knee counts as bent beyond this flexion, or once it opens faster than the hold rate (a stop
// that holds gives exactly 0, so an opening is the stop letting go, however small the flexion;
// release_speed is rounding's bound on "exactly 0"); only bent knees can strike, so every
// re-strike of a released knee is located.
constexpr double knee_clearance = 1e-6;
constexpr double release_speed = 1e-9;
constexpr double hold_rate_per_dt = 1.0;  // [rad / time^2], see WalkerSim::Impl::hold_rate
// An impact is located when the step ends this close past its exact start (penetration or
// overshoot past the stop).
constexpr double impact_tolerance = 1e-12;
// Placed on the mechanism, a foot or knee moves by up to ~1e-7 from where ODE has it; a step that
// ends this close to an impact is checked on the placed state.
constexpr double placement_margin = 1e-5;
// The impact step, as a fraction of dt: short enough that gravity and motion during it are
// negligible (the step is the impulse), long enough that ODE's force-based LCP stays well scaled.
constexpr double impact_step_fraction = 1e-6;
// A trailing foot whose contact point rises faster than this after the heel-strike impulse has
// left the ground (the impulse problem gives it exactly 0 when the ground still holds it).
constexpr double lift_off_speed = 1e-9;
// After a heel-strike impulse the landing foot's contact point has stopped: it moves down at less
// than this fraction of its landing speed (ODE's softness leaves ~1e-6 of it).
constexpr double landing_stop_fraction = 1e-3;
// Runaway energy: a passive walker only loses mechanical energy; a gain this large (in units of
// M·|g|·L) is the integrator exploding.
constexpr double energy_gain_limit = 0.05;
// Joints pulled apart by more than this fraction of the leg length mean the solver failed.
constexpr double joint_separation_limit = 1e-3;

std::string at_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << " at t=" << t;
  return s.str();
}

// The planar state of the bodies and where the stance foot touches: what interpolation between
// two steps works on.
struct Planar {
  std::array<double, WalkerSim::full_state_size> q;  // WalkerSim::full_state(): four angles, four rates
  double contact_y;
};

// The planar state at time t into a step of length h from a to b, for feet of radius R: angles by
// cubic Hermite interpolation with the rates as slopes (so the placed state's angles are C1 in the
// impact time across step boundaries), rates linearly, the contact point by Hermite with the
// rolling speed -R (stance shank rate) as slopes.
Planar hermite_between(const Planar& a, const Planar& b, double h, double t, double R) {
  const double u = t / h, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  std::array<double, WalkerSim::full_state_size> q{};
  for (int i = 0; i < 4; ++i) {
    q[i] = h00 * a.q[i] + h10 * h * a.q[i + 4] + h01 * b.q[i] + h11 * h * b.q[i + 4];
    q[i + 4] = (1 - u) * a.q[i + 4] + u * b.q[i + 4];
  }
  const double roll_a = -R * (a.q[4] - a.q[5]), roll_b = -R * (b.q[4] - b.q[5]);
  const double y = h00 * a.contact_y + h10 * h * roll_a + h01 * b.contact_y + h11 * h * roll_b;
  return {q, y};
}

// Illinois regula falsi on the step length for the first root of g (g(lo) < 0 <= g(hi)),
// `at(t)` putting the bodies at t and returning g there: superlinear and bracketing, it ends
// with the bodies at most impact_tolerance past the root, never before it (or the bracket
// shorter than 1e-14 of the time step dt).
template <class At>
double first_root(At&& at, double lo, double g_lo, double hi, double g_hi, double dt) {
  double f_lo = g_lo, f_hi = g_hi;  // Illinois-weighted ends
  int last_side = 0;
  bool at_hi = true;
  for (int iteration = 0; iteration < 100 && g_hi > impact_tolerance && hi - lo > 1e-14 * dt; ++iteration) {
    double t = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double g = at(t);
    at_hi = g >= 0.0;
    if (at_hi) {
      hi = t;
      g_hi = f_hi = g;
      if (last_side == 1) f_lo *= 0.5;
      last_side = 1;
    } else {
      lo = t;
      f_lo = g;
      if (last_side == -1) f_hi *= 0.5;
      last_side = -1;
    }
  }
  if (!at_hi) at(hi);
  return hi;
}

}  // namespace

struct WalkerSim::Impl {
  Walker walker;
  SimSettings settings;
  ode::World world;
  ode::ContactSettings contact;
  ode::WalkerBodies bodies;
  SimState state;
  std::vector<GaitEvent> events;
  bool done = false;
  Outcome outcome = Outcome::walking;
  std::string reason;
  double hip_z0 = 0.0, energy0 = 0.0;
  int box_contacts = 0, located_impacts = 0;
  unsigned judged = 0;

  // What the step loop asks of the bodies after every integration, asked once (a knee's flexion
  // rate, needed only at a stop, is asked of the bodies where it is needed: flexion_rate()).
  //
  // A straight knee's flexion is read only to ask whether it has opened past knee_clearance
  // (knee_opens): where the bodies' relative rotation already says it has not, ODE's hinge angle
  // (a square root and an atan2, ~0.6 % of a step's time each) is not asked and `flexion_measured`
  // is false: for 1.2 of the 2 knees a step in a walk (docs/results/benchmarks.md).  A bent knee's flexion, which the impact location and the events
  // read, is always ODE's own value (measure_flexion when a knee turns bent).
  struct Probe {
    std::array<double, 2> depth{}, flexion{};
    std::array<bool, 2> flexion_measured{};
  } probe;
  struct Armed {
    std::array<bool, 2> foot{false, false};
    std::array<bool, 2> knee{false, false};
  };
  // Impacts armed in a step that ended within placement_margin of them without reaching them on
  // the placed states: not registered from the raw state, which may be ~1e-7 past them.
  Armed unlocated;
  // Set by integrate_to_next_impact: it stopped at an impact (located), found on the interpolant
  // (placed).
  bool located = false, placed = false;
  int released_foot = -1;  // a foot whose contact has no friction in the impulse step (apply_impact)
  int trailing_foot = -1;  // the stance foot of the heel strike being applied
  bool struck_heel = false;  // a heel strike happened in this advance
  // Whether state() -> set_state() gives back the bodies' state exactly, rotation matrices included
  // (planar_at_start): the quaternions are canonical (end_step), and no rotation matrix is still
  // the one a placement gave (set_initial_pose, set_planar_state: ODE keeps it beside a quaternion
  // it does not rebuild it from) rather than the one a step rebuilt from the quaternion.
  bool canonical = false, rotations_from_placement = true;
  bool restorable() const { return canonical && !rotations_from_placement; }

  Impl(const Walker& w, const SimSettings& s)
      : walker(w), settings(s), contact{.coulomb_friction = s.coulomb_friction}, bodies(world, w, contact) {
    // Both build on located impacts: unlocated, a landing is found 1e-4 deep and the scheme that
    // holds resting contacts at depth 0 has nothing to stand on.
    settings.impact_steps = settings.impact_steps && settings.locate_impacts;
    settings.persistent_contacts = settings.persistent_contacts && settings.locate_impacts;
    const InitialPose pose = initial_pose(w.genes);
    bodies.set_initial_pose(pose.back_leg_angle, pose.front_leg_angle, pose.hip_height, w.options.initial_push);
    bodies.canonicalise_quaternions();
    state.bodies = bodies.state();
    // The foot further ahead stands; the one behind swings first (section 4: the back leg).
    state.stance_leg = bodies.foot_lowest_point(1).y() >= bodies.foot_lowest_point(0).y() ? 1 : 0;
    if (w.options.stance_knee_latch) lock_knee(state.stance_leg, true);
    sync_knee_stops();
    hip_z0 = bodies.hip().z();
    energy0 = bodies.energy();
    measure();
  }

  // The flow: ODE steps with the contacts and knee stops this instant calls for.

  // The knee stops as the bookkeeping says (latched, resting on the stop, or bent), for a step of
  // this kind.  A step shorter than dt holds a resting knee both ways: ODE enforces the joints'
  // velocity constraints one step late (the centripetal part of their forces arrives as an impulse
  // at the start of the next step), and in a short step that impulse outweighs the step's forces
  // and can pull a lightly loaded stop open, which a full step with the same forces would not; a
  // real release waits for the next full step.  In an impact step a bent knee within
  // knee_clearance of its stop takes part in the impulse problem (an impulse that drives it into
  // the stop meets the stop, as it would a knee resting there).
  // A settling step (settle_before_impact) is a short step in which the impact just located does
  // not happen yet: its knee has no stop, its foot passes.
  enum class StepKind { full, partial, settle, impact };
  bool at_stop(int i, StepKind kind) const {
    return !state.knee_bent[i] || (kind == StepKind::impact && probe.flexion[i] <= knee_clearance);
  }
  void sync_knee_stops(StepKind kind = StepKind::full, std::array<bool, 2> hold = {false, false}) {
    using K = ode::WalkerBodies::KneeStop;
    const bool short_step = kind == StepKind::partial || kind == StepKind::settle;
    for (int i = 0; i < 2; ++i) {
      const bool at_stop = this->at_stop(i, kind);
      K mode = K::bent;
      if (state.knee_locked[i] || hold[i]) mode = K::held;
      else if (!settings.persistent_contacts) mode = K::bent;
      else if (at_stop) mode = short_step ? K::held : K::resting;
      else if (kind == StepKind::settle) mode = K::none;
      bodies.set_knee_stop(i, mode, knee_clearance);
    }
  }

  void lock_knee(int leg, bool locked) {
    state.knee_locked[leg] = locked;
    sync_knee_stops();
  }

  // The feet's ground contacts for a step of this kind; a short step holds a resting foot both
  // ways, for the reason it holds a resting knee.
  std::array<ode::WalkerBodies::FootGround, 2> foot_ground(StepKind kind) const {
    using G = ode::WalkerBodies::FootGround;
    const bool short_step = kind == StepKind::partial || kind == StepKind::settle;
    std::array<G, 2> g{};
    for (int i = 0; i < 2; ++i)
      g[i] = !settings.persistent_contacts                  ? G::collide
             : kind == StepKind::impact && i == released_foot ? G::frictionless
             : state.foot_down[i]                           ? (short_step ? G::held : G::resting)
             : state.foot_cleared[i] && kind != StepKind::settle ? G::may_land
                                                            : G::passes;
    return g;
  }

  // One dWorldStep of length h from the current state with this instant's contacts.  World ERP is
  // scaled by h/dt so a partial step pushes penetrations out at the same speed as a full one, and
  // (with impact steps) CFM too, so the constraints are as stiff in a short step as in a full one
  // (ODE's CFM acts as CFM/h in velocity terms).  An impact step corrects no position error: it
  // is the impulse alone.
  void integrate(double h, bool impact = false, bool settle = false) {
    const double scale = h / settings.dt;
    const bool partial = !impact && scale < 1.0 - 1e-9;
    if (partial) sync_knee_stops(settle ? StepKind::settle : StepKind::partial);
    const double depth_rate = impact ? 0.0 : contact.erp / settings.dt;
    // Before the joints are made: a ball joint takes the world's ERP and CFM when it is created.
    dWorldSetERP(world.id(), impact ? 0.0 : contact.erp * scale);
    if (settings.impact_steps) dWorldSetCFM(world.id(), contact.cfm * scale);
    const StepKind kind = impact ? StepKind::impact : settle ? StepKind::settle : partial ? StepKind::partial : StepKind::full;
    box_contacts += bodies.add_ground_contacts(world.contacts(), foot_ground(kind), depth_rate) > 0 ? 1 : 0;
    dWorldStep(world.id(), h);
    canonical = rotations_from_placement = false;  // every rotation matrix rebuilt from its quaternion
    dJointGroupEmpty(world.contacts());
    if (partial) sync_knee_stops();
    measure();
  }

  void measure() {
    for (int i = 0; i < 2; ++i) {
      probe.depth[i] = bodies.foot_depth(i);
      probe.flexion_measured[i] = false;
      if (state.knee_bent[i] || !bodies.knee_surely_within(i, knee_clearance)) measure_flexion(i);
    }
  }
  void measure_flexion(int i) {
    if (probe.flexion_measured[i]) return;
    probe.flexion[i] = bodies.knee_flexion(i);
    probe.flexion_measured[i] = true;
  }
  // Of the state the probe was measured on: every measure() follows the change of state it probes.
  double flexion_rate(int i) const { return bodies.knee_flexion_rate(i); }

  // The part of the probe the next step reads before its first integration measures it all again
  // (armed(): the airborne feet's depths, the free bent knees' flexions), the rest left as it was,
  // measured again only where canonicalising moved a body it depends on (the probe was measured
  // on the state just before: every measure() follows the change of state it probes).  One knee
  // flexion (ODE's hinge angle) costs ~320 instructions, a tenth of what the loop adds to ODE's
  // step: measuring all after canonicalising was 2 % of a step (docs/results/benchmarks.md).
  void measure_guards(const ode::WalkerBodies::Moved& moved) {
    for (int i = 0; i < 2; ++i) {
      if (!state.foot_down[i] && moved.shank[i]) probe.depth[i] = bodies.foot_depth(i);
      if (state.knee_bent[i] && !state.knee_locked[i] && (moved.thigh[i] || moved.shank[i]))
        probe.flexion[i] = bodies.knee_flexion(i);
    }
  }

  // ODE leaves each step's bodies off their joints' velocity constraints by the step's centripetal
  // part (it enforces them at the next step), and an impact step would fold that correction into
  // the impact's new set of contacts and stops (in which the trailing foot, say, lets go): the
  // result would depend on how far into a step the impact fell.  So first a short step with the
  // pre-impact contacts and stops held applies it.
  void settle_before_impact() {
    const double h = impact_step_fraction * settings.dt;
    integrate(h, /*impact=*/false, /*settle=*/true);
    state.time += h;
  }

  std::array<double, full_state_size> full_state() const {
    const int st = state.stance_leg, sw = 1 - st;
    return {bodies.thigh_angle(st), bodies.knee_flexion(st), bodies.thigh_angle(sw), bodies.knee_flexion(sw),
            bodies.thigh_rate(st), bodies.knee_flexion_rate(st), bodies.thigh_rate(sw), bodies.knee_flexion_rate(sw)};
  }

  // The guards (witness functions): impacts that may start in a step, how far past them it went,
  // the events a step ended on, and the run's fall and blow-up checks.

  // Impacts that may start in the next step: airborne feet above the ground, bent knees off their
  // stops.  With impact steps, near an impact (within placement_margin) this is judged on the
  // bodies placed on the mechanism, where impacts are located (integrate_to_next_impact).
  Armed armed() {
    auto candidates = [&](const Probe& p) {
      Armed a;
      for (int i = 0; i < 2; ++i) {
        a.foot[i] = !state.foot_down[i] && p.depth[i] < 0.0;
        a.knee[i] = state.knee_bent[i] && !state.knee_locked[i] && p.flexion[i] > 0.0;
      }
      return a;
    };
    if (!interpolate_impacts()) return candidates(probe);
    bool near = false;
    for (int i = 0; i < 2; ++i) {
      near |= !state.foot_down[i] && std::abs(probe.depth[i]) < placement_margin;
      near |= state.knee_bent[i] && !state.knee_locked[i] && std::abs(probe.flexion[i]) < placement_margin;
    }
    return candidates(near ? placed_probe() : probe);
  }
  bool interpolate_impacts() const { return settings.impact_steps && settings.persistent_contacts; }

  // The probe of the bodies placed exactly on the mechanism; the bodies and probe are put back
  // (exactly: the step loop's states between steps have canonical quaternions).
  Probe placed_probe() {
    const ode::WalkerBodyStates raw = bodies.state();
    const Probe kept = probe;
    place(bodies.foot_lowest_point(state.stance_leg).y(), full_state());
    measure();
    const Probe placed = probe;
    bodies.set_state(raw);
    probe = kept;
    return placed;
  }

  // How far past its start the earliest armed impact has gone: the largest of the armed feet's
  // depths and the armed knees' overshoots past their stops (< 0 none crossed yet; -inf if none
  // armed).  Continuous in the step length, so its first root is the earliest impact.
  double overshoot(const Armed& a) const {
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2; ++i) {
      if (a.foot[i]) worst = std::max(worst, probe.depth[i]);
      if (a.knee[i]) worst = std::max(worst, -probe.flexion[i]);
    }
    return worst;
  }

  // Below this opening rate a knee's flight off its stop would last less than about two steps
  // (knee accelerations are ~1 rad/time^2), too short to resolve: it is held instead.  Holding it
  // differs from the release and located re-strike it stands for by O(rate^2 / acceleration),
  // 1e-6 at dt 0.001, shrinking as dt^2.
  double hold_rate() const { return hold_rate_per_dt * settings.dt; }
  bool knee_opens(int i) const {
    if (probe.flexion_measured[i] && probe.flexion[i] > knee_clearance) return true;  // unmeasured: within it
    return settings.persistent_contacts && !state.knee_locked[i] && flexion_rate(i) > hold_rate();
  }

  bool lifting(int leg) const { return bodies.foot_normal_velocity(leg) > lift_off_speed; }

  // The events the guards see after a step, leg by leg, each with its reset.
  void detect_events(bool after_impact = false) {
    const auto knees = state.knee_bent;
    for (int i = 0; i < 2; ++i) {
      foot_event(i);
      knee_event(i, after_impact);
    }
    if (state.knee_bent != knees) sync_knee_stops();
  }

  // A foot down rises clear of the ground (toe-off); an airborne one is found clear of it or lands.
  void foot_event(int i) {
    const double depth = probe.depth[i];
    if (state.foot_down[i] && depth < -foot_clearance) {
      state.foot_down[i] = false;
      state.foot_cleared[i] = true;
      record(GaitEventKind::toe_off, i, bodies.foot_lowest_point(i));
    } else if (!state.foot_down[i] && !state.foot_cleared[i] && settings.persistent_contacts) {
      state.foot_cleared[i] = depth < 0.0;
    } else if (!state.foot_down[i] && depth >= 0.0 && !unlocated.foot[i]) {
      foot_lands(i);
    }
  }

  // A straight knee opens, or a bent one reaches its stop (a knee strike).  After an impact step,
  // a bent knee the impulse left on its stop (within knee_clearance, not opening) has struck it.
  void knee_event(int i, bool after_impact) {
    const double flexion = probe.flexion[i];
    if (!state.knee_bent[i] && knee_opens(i)) {
      state.knee_bent[i] = true;
      measure_flexion(i);
    } else if (state.knee_bent[i] && !unlocated.knee[i] &&
               (flexion <= 0.0 || (after_impact && flexion <= knee_clearance && flexion_rate(i) <= release_speed))) {
      state.knee_bent[i] = false;
      // A knee strike has no contact point: the event carries the hip position.
      record(GaitEventKind::knee_strike, i, bodies.hip());
      if (walker.options.stance_knee_latch) lock_knee(i, true);
    }
  }

  // The guards on the whole run: a fall, a blow-up, then the limits.
  void judge() {
    const double t = state.time;
    // The full-state checks cost as much as a tenth of a step; a blow-up grows over many steps,
    // so every 8th step finds it as surely (the hip checks run every step).
    const bool full_check = (++judged % 8) == 0;
    if (fell_or_blew_up(t, full_check)) return;
    if (settings.box_contact_is_fall && box_contacts > 0)
      return finish(Outcome::fell, "a thigh or shank box touched the ground" + at_time(t));
    if (settings.stall_time > 0 && t - state.last_heel_strike_time > settings.stall_time)
      return finish(Outcome::stalled, message("no heel strike for ", settings.stall_time, " time units", at_time(t)));
    if (settings.max_steps > 0 && state.steps >= settings.max_steps)
      return finish(Outcome::walking, "reached the step limit");
    if (settings.max_time > 0 && t >= settings.max_time - 1e-9 * settings.dt)
      return finish(Outcome::walking, "reached the time limit");
  }

  // True when the run has ended: the hip fell or rose too far, or (on a full check) the state is
  // not finite or the solver failed.
  bool fell_or_blew_up(double t, bool full_check) {
    const double z = bodies.hip().z();
    if (!std::isfinite(z) || (full_check && !bodies.finite()))
      return stop(Outcome::blew_up, "state became NaN" + at_time(t));
    if (z < settings.fall_fraction * hip_z0)
      return stop(Outcome::fell, message("hip fell below ", settings.fall_fraction, " of its start height", at_time(t)));
    if (z > settings.hip_rise_limit * hip_z0)
      return stop(Outcome::blew_up, message("hip rose above ", settings.hip_rise_limit, " times its start height", at_time(t)));
    return full_check && solver_failed(t);
  }

  // A joint pulled apart or mechanical energy gained: the integrator exploding.
  bool solver_failed(double t) {
    const double L = bodies.leg_length();
    if (bodies.hip_separation() > joint_separation_limit * L || bodies.knee_separation(0) > joint_separation_limit * L ||
        bodies.knee_separation(1) > joint_separation_limit * L)
      return stop(Outcome::blew_up, "a joint pulled apart" + at_time(t));
    const double gain = (bodies.energy() - energy0) / (bodies.total_mass() * walker.gravity * L);
    if (gain > energy_gain_limit)
      return stop(Outcome::blew_up, message("mechanical energy rose by ", gain, " M|g|L", at_time(t)));
    return false;
  }

  // Locating an impact inside the step: on the interpolant between its ends, or by shortened steps.

  // The bodies placed exactly on the planar mechanism: stance foot's lowest point at y, full state c.
  void place(double contact_y, const std::array<double, full_state_size>& c) {
    bodies.set_planar_state(state.stance_leg, contact_y, c);
    canonical = false;
    rotations_from_placement = true;
  }

  Planar planar() const { return {full_state(), bodies.foot_lowest_point(state.stance_leg).y()}; }

  // The bodies placed exactly on the planar mechanism at time t into a step of length h from a
  // to b (hermite_between).
  void place_between(const Planar& a, const Planar& b, double h, double t) {
    const Planar p = hermite_between(a, b, h, t, walker.genes.sphere_radius);
    place(p.contact_y, p.q);
  }

  // Advances by `remaining` or less: up to the start of the first new impact inside it.  With
  // impact steps the instant is found on the interpolant between the step's two ends and the
  // bodies are placed there (`placed`): the impact's state then depends smoothly on when it falls
  // in the step, where a shortened ODE step leaves kinks of order dt in the stride map each time an
  // impact crosses a step boundary.  Otherwise (or when the placed end state has not reached the
  // impact) the step itself is shortened.  Sets `located` when it stopped at an impact.
  double integrate_to_next_impact(double remaining) {
    located = placed = false;
    const Armed a = armed();
    unlocated = Armed{};
    const ode::WalkerBodyStates start = bodies.state();
    const double over_start = overshoot(a);
    const bool interpolate = interpolate_impacts();
    std::optional<Planar> from;
    if (interpolate && !restorable()) from = planar();
    integrate(remaining);
    const double over_end = overshoot(a);
    // Placing the bodies on the mechanism moves a foot by the joints' drift and the stance foot's
    // hover (~1e-7): whether an impact happened in this step is decided on the placed states, so
    // the decision agrees with the interpolant on both sides of every step boundary.
    if (interpolate && over_end > -placement_margin) {
      if (!from) from = planar_at_start(start, remaining);
      if (const auto h = locate_on_interpolant(a, *from, remaining)) return *h;
    }
    if (!settings.locate_impacts || over_end < 0.0) return remaining;
    return locate_by_shortened_step(a, start, over_start, remaining, interpolate ? std::nullopt : std::optional(over_end));
  }

  // The planar state at the start of the step of length h just taken from `start`, and the bodies
  // back at its end.  Only steps that end near an impact need it (a few in a stride), and it costs
  // ~3 % of a step (two hinge angles, two thigh angles, their rates), so a step from a restorable()
  // start takes it by going back and taking the step again; from any other start it is taken
  // before the step.  Both ways give the same bits: set_state restores such a start exactly, and
  // ODE's step is a function of the bodies' state, the joints and the world's settings alone (no
  // warm start; a test takes 3,000 steps twice each).
  Planar planar_at_start(const ode::WalkerBodyStates& start, double h) {
    bodies.set_state(start);
    const Planar p = planar();
    const int counted = box_contacts;
    integrate(h);
    box_contacts = counted;
    return p;
  }

  // The impact's instant on the interpolant between the step's ends (the bodies placed there), or
  // the whole step when the placed end has not reached it; nothing (the bodies back at the step's
  // end) when the placed start is already past it: the raw state's overshoot then decides.
  std::optional<double> locate_on_interpolant(const Armed& a, const Planar& from, double remaining) {
    const ode::WalkerBodyStates end = bodies.state();
    const Planar to = planar();
    auto placed_at = [&](double t) {
      place_between(from, to, remaining, t);
      measure();
      return overshoot(a);
    };
    const double over_placed_start = placed_at(0.0), over_placed_end = placed_at(remaining);
    if (over_placed_end >= 0.0 && over_placed_start < 0.0) {
      ++located_impacts;
      located = placed = true;
      return first_root(placed_at, 0.0, over_placed_start, remaining, over_placed_end, settings.dt);
    }
    bodies.set_state(end);
    measure();
    if (over_placed_end < 0.0) {
      unlocated = a;
      return remaining;
    }
    return std::nullopt;
  }

  // The impact's instant by shortened ODE steps from `start`; `over_end`: the overshoot at the end
  // of the full step when the bodies are still there (else the full step is taken again).
  double locate_by_shortened_step(const Armed& a, const ode::WalkerBodyStates& start, double over_start, double remaining,
                                  std::optional<double> over_end) {
    ++located_impacts;
    located = true;
    auto stepped_to = [&](double t) {
      bodies.set_state(start);
      integrate(t);
      return overshoot(a);
    };
    return first_root(stepped_to, 0.0, over_start, remaining, over_end ? *over_end : stepped_to(remaining), settings.dt);
  }

  // The resets: what an event does to the bodies and the bookkeeping.

  // A heel strike when the swing foot lands far enough ahead of the stance foot, else a scuff.
  void foot_lands(int i) {
    state.foot_down[i] = true;
    state.foot_cleared[i] = false;
    const Eigen::Vector3d foot = bodies.foot_lowest_point(i);
    const double ahead = foot.y() - bodies.foot_lowest_point(state.stance_leg).y();
    if (i != state.stance_leg && ahead >= settings.min_step_fraction * bodies.leg_length()) {
      heel_strike(i, foot);
    } else {
      ++state.scuffs;
    }
  }

  void heel_strike(int leg, const Eigen::Vector3d& foot) {
    const int old_stance = state.stance_leg;
    state.steps += 1;
    state.stance_leg = leg;
    state.last_heel_strike_time = state.time;
    record(GaitEventKind::heel_strike, leg, foot);
    trailing_foot = old_stance;
    struck_heel = true;
    if (walker.options.stance_knee_latch) lock_knee(old_stance, false);
  }

  void record(GaitEventKind kind, int leg, const Eigen::Vector3d& where) {
    GaitEvent e;
    e.kind = kind;
    e.time = state.time;
    e.leg = leg;
    e.step = state.steps;
    e.foot_x = where.x();
    e.foot_y = where.y();
    e.foot_z = where.z();
    e.hip_y = bodies.hip().y();
    events.push_back(e);
  }

  // One impulse step from `before` (the bodies are there): a knee the impulse lets go of slower
  // than hold_rate() is held, solved again with its stop two-sided.
  void solve_impact(const ode::WalkerBodyStates& before, double h) {
    std::array<bool, 2> in_problem{};
    for (int i = 0; i < 2; ++i) in_problem[i] = !state.knee_locked[i] && at_stop(i, StepKind::impact);
    sync_knee_stops(StepKind::impact);
    integrate(h, /*impact=*/true);
    std::array<bool, 2> hold{};
    for (int i = 0; i < 2; ++i) {
      if (!in_problem[i] || !settings.persistent_contacts) continue;
      const double rate = flexion_rate(i);
      hold[i] = rate > release_speed && rate <= hold_rate();
    }
    if (hold[0] || hold[1]) {
      bodies.set_state(before);
      sync_knee_stops(StepKind::impact, hold);
      integrate(h, /*impact=*/true);
    }
  }

  // The impulse of the impact just located, in a step of its own; then the trailing foot of a
  // heel strike leaves the ground unless the impulse left it pressed.
  //
  // With Coulomb friction a trailing foot that the impulse lifts is solved again with a
  // frictionless contact.  ODE bounds a friction row by mu times the normal force of the problem
  // solved without friction (dContactApprox1 in its LCP solver); when that force is positive and
  // the full problem's is zero, the unloaded foot keeps a tangential impulse, as with unbounded
  // friction.  A contact that separates carries no impulse, friction included, so the second
  // solution is the consistent one when the foot still lifts and the landing foot has stopped;
  // otherwise the first stands (ODE's solver can fail on the second problem: measured once, at
  // dt 0.00025, where the impulse step is 2.5e-10 long).  On evolved-curriculum-slope0.21 the held
  // foot cut the trailing knee's rate after heel strike by 3 % at every dt (docs/crosscheck.md).
  void apply_impact() {
    const double h = impact_step_fraction * settings.dt;
    bodies.canonicalise_quaternions();
    const ode::WalkerBodyStates before = bodies.state();
    const int landing = trailing_foot >= 0 ? 1 - trailing_foot : -1;
    const double landing_speed = landing >= 0 ? bodies.foot_normal_velocity(landing) : 0.0;
    solve_impact(before, h);
    if (settings.coulomb_friction > 0.0 && trailing_foot >= 0 && state.foot_down[trailing_foot] && lifting(trailing_foot))
      solve_impact_frictionless_trailing_foot(before, h, landing, landing_speed);
    state.time += h;
    detect_events(/*after_impact=*/true);
    sync_knee_stops();
    if (trailing_foot >= 0 && state.foot_down[trailing_foot] && lifting(trailing_foot)) trailing_foot_leaves();
    trailing_foot = -1;
  }

  // The impulse solved again with the trailing foot's contact frictionless; kept when the foot
  // still lifts and the landing foot has stopped, else the first solution (the bodies' state now)
  // is put back.
  void solve_impact_frictionless_trailing_foot(const ode::WalkerBodyStates& before, double h, int landing, double landing_speed) {
    const ode::WalkerBodyStates first = bodies.state();
    released_foot = trailing_foot;
    bodies.set_state(before);
    solve_impact(before, h);
    released_foot = -1;
    const bool landed = bodies.foot_normal_velocity(landing) > landing_stop_fraction * landing_speed;
    if (!(landed && lifting(trailing_foot))) {
      bodies.set_state(first);
      measure();
    }
  }

  void trailing_foot_leaves() {
    state.foot_down[trailing_foot] = false;
    state.foot_cleared[trailing_foot] = probe.depth[trailing_foot] < 0.0;
    record(GaitEventKind::toe_off, trailing_foot, bodies.foot_lowest_point(trailing_foot));
  }

  // The bodies placed exactly on the planar mechanism the coordinates describe (stance foot on the
  // ground where it stands, rolling) and the bookkeeping of a state just after a heel strike: the
  // trailing foot has left unless it is not rising (what apply_impact decides in a walk); a
  // trailing foot that a perturbed state puts inside the ground passes out freely rather than
  // being pushed out.
  void place_on_full_state(const std::array<double, full_state_size>& c) {
    const double contact_y = bodies.foot_lowest_point(state.stance_leg).y();
    place(contact_y, c);
    bodies.canonicalise_quaternions();
    measure();
    const int sw = 1 - state.stance_leg;
    state.foot_down = {true, true};
    state.foot_cleared = {false, false};
    if (settings.persistent_contacts && settings.impact_steps && lifting(sw)) {
      state.foot_down[sw] = false;
      state.foot_cleared[sw] = probe.depth[sw] < 0.0;
    }
    for (int i = 0; i < 2; ++i) {
      state.knee_bent[i] = knee_opens(i);
      if (state.knee_bent[i]) measure_flexion(i);
    }
    sync_knee_stops();
    state.last_heel_strike_time = state.time;
  }

  // The step loop.

  // One step of the hybrid system: the flow up to the first impact in it (or its end), the events
  // its guards saw, and the impact's reset; returns how far it went.
  double step_to_next_impact(double remaining) {
    const double h = integrate_to_next_impact(remaining);
    state.time += h;
    if (located && !placed && settings.impact_steps && settings.persistent_contacts) settle_before_impact();
    detect_events();
    if (located && settings.impact_steps) apply_impact();
    return h;
  }

  // The end of a time step: the state canonical (and, after a heel strike, on the mechanism), then
  // judged.
  void end_step() {
    trailing_foot = -1;
    // With impact steps the state just after a heel strike is re-placed from its planar
    // coordinates: ODE's joint drift (~2e-7 at ERP 0.2) and out-of-plane rounding go, and the
    // stride map restarted from a walk's state is that walk's own next step.
    if (struck_heel && settings.impact_steps && settings.persistent_contacts) place_on_full_state(full_state());
    struck_heel = false;
    measure_guards(bodies.canonicalise_quaternions());  // of the canonical state, as a restored run would measure it
    canonical = true;
    judge();
  }

  bool advance() {
    if (done) return false;
    try {
      if (settings.align_steps_to_impacts) {
        // Up to the next impact or a full step: the steps after an impact start at the impact, so
        // a stride's integration grid is fixed relative to its own impacts and the stride map is a
        // continuous function of the section state (no dependence on the phase of a global grid).
        step_to_next_impact(settings.dt);
      } else {
        double remaining = settings.dt;
        for (int impacts = 0; remaining > 1e-12 * settings.dt && impacts < 16; ++impacts)
          remaining -= step_to_next_impact(remaining);
      }
      end_step();
    } catch (const ode::OdeError& e) {
      finish(Outcome::ode_error, e.what() + at_time(state.time));
    }
    return !done;
  }

  void finish(Outcome o, std::string why) {
    done = true;
    outcome = o;
    reason = std::move(why);
  }

  bool stop(Outcome o, std::string why) {
    finish(o, std::move(why));
    return true;
  }

  // Builds a failure message only when there is a failure: a stream per step would cost more
  // than the checks.
  template <class... Parts>
  static std::string message(const Parts&... parts) {
    std::ostringstream s;
    s.precision(4);
    (s << ... << parts);
    return s.str();
  }
};

WalkerSim::WalkerSim(const Walker& walker, const SimSettings& settings)
    : impl_((validate(settings), std::make_unique<Impl>(walker, settings))) {}
WalkerSim::~WalkerSim() = default;
WalkerSim::WalkerSim(WalkerSim&&) noexcept = default;
WalkerSim& WalkerSim::operator=(WalkerSim&&) noexcept = default;

bool WalkerSim::advance() { return impl_->advance(); }
bool WalkerSim::finished() const { return impl_->done; }
Outcome WalkerSim::outcome() const { return impl_->outcome; }
const std::string& WalkerSim::reason() const { return impl_->reason; }
double WalkerSim::time() const { return impl_->state.time; }
int WalkerSim::steps() const { return impl_->state.steps; }
int WalkerSim::stance_leg() const { return impl_->state.stance_leg; }
int WalkerSim::scuffs() const { return impl_->state.scuffs; }
int WalkerSim::box_contacts() const { return impl_->box_contacts; }
int WalkerSim::located_impacts() const { return impl_->located_impacts; }
const std::vector<GaitEvent>& WalkerSim::events() const { return impl_->events; }
double WalkerSim::start_hip_height() const { return impl_->hip_z0; }
double WalkerSim::start_energy() const { return impl_->energy0; }
double WalkerSim::foot_depth(int leg) const { return impl_->bodies.foot_depth(leg); }
double WalkerSim::total_mass() const { return impl_->bodies.total_mass(); }
double WalkerSim::leg_length() const { return impl_->bodies.leg_length(); }

LegKinematics WalkerSim::leg(int i) const {
  const auto& b = impl_->bodies;
  return {b.thigh_angle(i), b.thigh_rate(i), b.shank_angle(i), b.shank_rate(i), b.knee_flexion(i), b.knee_flexion_rate(i)};
}

Sample WalkerSim::sample() const {
  const auto& b = impl_->bodies;
  Sample s;
  s.time = impl_->state.time;
  const Eigen::Vector3d hip = b.hip(), v = b.hip_velocity();
  for (int k = 0; k < 3; ++k) {
    s.hip[k] = hip[k];
    s.hip_velocity[k] = v[k];
  }
  s.hip_angle = b.thigh_angle(1) - b.thigh_angle(0);
  s.hip_rate = b.thigh_rate(1) - b.thigh_rate(0);
  for (int i = 0; i < 2; ++i) {
    s.knee[i] = b.knee_flexion(i);
    s.knee_rate[i] = b.knee_flexion_rate(i);
    s.thigh_angle[i] = b.thigh_angle(i);
    s.thigh_rate[i] = b.thigh_rate(i);
    s.foot_contact[i] = impl_->state.foot_down[i];
  }
  s.energy = b.energy();
  s.stance_leg = impl_->state.stance_leg;
  return s;
}

SceneSnapshot WalkerSim::scene() const {
  SceneSnapshot s = impl_->bodies.snapshot();
  s.time = impl_->state.time;
  s.steps = impl_->state.steps;
  return s;
}

std::array<double, WalkerSim::section_size> WalkerSim::section() const {
  const auto f = impl_->full_state();
  return {f[0], f[2], f[3], f[4], f[6], f[7]};
}

std::array<double, WalkerSim::full_state_size> WalkerSim::full_state() const { return impl_->full_state(); }

void WalkerSim::restart_from_section(const std::array<double, section_size>& c) {
  restart_from_full_state({c[0], 0.0, c[1], c[2], c[3], 0.0, c[4], c[5]});  // stance knee straight and still
}

void WalkerSim::restart_from_full_state(const std::array<double, full_state_size>& full) {
  impl_->place_on_full_state(full);
  impl_->done = false;
  impl_->outcome = Outcome::walking;
  impl_->reason.clear();
}

SimState WalkerSim::capture() const {
  SimState s = impl_->state;
  s.bodies = impl_->bodies.state();
  return s;
}

void WalkerSim::restore(const SimState& state) {
  impl_->state = state;
  impl_->bodies.set_state(state.bodies);
  impl_->canonical = false;  // not known of a state from outside: the next step measures its start first
  impl_->sync_knee_stops();
  impl_->measure();
  impl_->done = false;
  impl_->outcome = Outcome::walking;
  impl_->reason.clear();
}

}  // namespace pdw
