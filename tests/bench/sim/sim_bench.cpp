// pdw's step loop (impact location, impact steps, persistent contacts, events, outcome checks)
// against a bare loop of ground collision + dWorldStep on the same bodies, and against the step
// loop without impact steps and persistent contacts (ODE re-deciding contacts from dCollide each
// step, the section after a full step), the same simulated time, in the same run.
//
//   pdw_sim_bench [max_time=300] [rounds=3] [only=all|bare|plain|pdw]
//
// The three loops run interleaved, a chunk of steps each in turn, the order reversed every chunk:
// on a shared machine whose speed drifts (a VM, neighbours' jobs), drift and load then fall on all
// three alike instead of on whichever ran last.  Each loop is warmed up (its own throwaway run)
// before timing.  Figures are per step, in thread CPU time (what a neighbour's time slice does not
// add) and in wall time.  `only` runs one loop alone (for callgrind, whose counts the load does not
// move).
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>

#include "sim/ode/walker_bodies.hpp"
#include "sim/walker_sim.hpp"
#include "shared/walkers.hpp"
#include "model/initial_pose.hpp"

using namespace pdw;

namespace {

// Ground collision + dWorldStep, nothing else: the same bodies, contacts as ODE's dCollide finds
// them, the same world ERP/CFM as pdw's full steps.
struct BareLoop {
  ode::World world;
  ode::WalkerBodies bodies;
  double dt;
  BareLoop(const Walker& w, double dt) : bodies(world, w, ode::ContactSettings{}), dt(dt) {
    const InitialPose p = initial_pose(w.genes);
    bodies.set_initial_pose(p.back_leg_angle, p.front_leg_angle, p.hip_height, w.options.initial_push);
  }
  void step() {
    using G = ode::WalkerBodies::FootGround;
    bodies.add_ground_contacts(world.contacts(), {G::collide, G::collide}, 0.0);
    dWorldStep(world.id(), dt);
    dJointGroupEmpty(world.contacts());
  }
};

double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double wall_seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Timed {
  double cpu = 0, wall = 0;
  template <class F>
  void add(F&& run) {
    const double c0 = thread_seconds(), w0 = wall_seconds();
    run();
    cpu += thread_seconds() - c0;
    wall += wall_seconds() - w0;
  }
};

SimSettings plain_settings(SimSettings s) {
  s.impact_steps = s.persistent_contacts = false;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Walker w = pdw_test::slope005_walker();
  SimSettings s;
  s.max_time = argc > 1 ? std::atof(argv[1]) : 300;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 3;
  const long steps = static_cast<long>(s.max_time / s.dt);
  const std::string only = argc > 3 ? argv[3] : "all";
  if (only != "all" && only != "bare" && only != "plain" && only != "pdw") {
    std::fprintf(stderr, "pdw_sim_bench: only '%s': expected all, bare, plain or pdw\n", only.c_str());
    return 2;
  }
  const auto runs = [&](const char* loop) { return only == "all" || only == loop; };
  constexpr long chunk = 2000;  // steps: ~5 ms, long next to a cache's warm-up, short next to drift
  {  // warm-up: code, ODE's step memory and the CPU's clock, on throwaway runs of each loop
    BareLoop bare(w, s.dt);
    SimSettings warm = s;
    warm.max_time = chunk * s.dt;
    WalkerSim plain(w, plain_settings(warm)), full(w, warm);
    for (long i = 0; i < chunk && runs("bare"); ++i) bare.step();
    while (runs("plain") && plain.advance()) {}
    while (runs("pdw") && full.advance()) {}
  }
  for (int round = 0; round < rounds; ++round) {
    BareLoop bare(w, s.dt);
    WalkerSim plain(w, plain_settings(s)), full(w, s);
    Timed t_bare, t_plain, t_full;
    for (long done = 0, k = 0; done < steps; done += chunk, ++k) {
      const long n = std::min(chunk, steps - done);
      std::array<std::function<void()>, 3> loops{
          [&] { if (runs("bare")) t_bare.add([&] { for (long i = 0; i < n; ++i) bare.step(); }); },
          [&] { if (runs("plain")) t_plain.add([&] { for (long i = 0; i < n && plain.advance(); ++i) {} }); },
          [&] { if (runs("pdw")) t_full.add([&] { for (long i = 0; i < n && full.advance(); ++i) {} }); }};
      if (k % 2 == 0)
        for (int j = 0; j < 3; ++j) loops[j]();
      else
        for (int j = 2; j >= 0; --j) loops[j]();
    }
    const auto us = [&](double seconds) { return 1e6 * seconds / steps; };
    if (runs("bare")) {
      const double z = bare.bodies.hip().z(), z0 = initial_pose(w.genes).hip_height;
      std::printf("round %d: bare loop %.3f us/step CPU, %.3f wall (hip at %.3f of its start height)\n", round,
                  us(t_bare.cpu), us(t_bare.wall), z / z0);
    }
    if (runs("plain"))
      std::printf("round %d: without impact steps/persistent contacts %.3f us/step CPU, %.3f wall (%d steps, %d impacts located)\n",
                  round, us(t_plain.cpu), us(t_plain.wall), plain.steps(), plain.located_impacts());
    if (runs("pdw"))
      std::printf("round %d: pdw loop %.3f us/step CPU, %.3f wall (%d steps walked, %d impacts located)\n", round,
                  us(t_full.cpu), us(t_full.wall), full.steps(), full.located_impacts());
    if (only == "all")
      std::printf("round %d: ratio to bare, CPU: pdw %.3f, without %.3f; pdw to without %.3f | wall: pdw %.3f, without %.3f\n",
                  round, t_full.cpu / t_bare.cpu, t_plain.cpu / t_bare.cpu, t_full.cpu / t_plain.cpu,
                  t_full.wall / t_bare.wall, t_plain.wall / t_bare.wall);
  }
}
