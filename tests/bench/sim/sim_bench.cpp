// pdw's step loop (impact location, impact steps, persistent contacts, events, outcome checks)
// against a bare loop of ground collision + dWorldStep on the same bodies, and against the step
// loop without impact steps and persistent contacts (ODE re-deciding contacts from dCollide each
// step, the section after a full step), the same simulated time, in the same run.
//
//   pdw_sim_bench [max_time=300] [rounds=3] [only=all|bare|plain|pdw]
//
// `only` runs one loop (for callgrind or `perf stat -e instructions`, whose counts the load does
// not move); its wall figures are then printed alone.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/ode/walker_bodies.hpp"
#include "sim/walker_sim.hpp"
#include "shared/walkers.hpp"
#include "model/initial_pose.hpp"

using namespace pdw;
using Clock = std::chrono::steady_clock;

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
  const auto seconds_since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  for (int round = 0; round < rounds; ++round) {
    double bare = 0, before = 0, full = 0;
    if (runs("bare")) {
      ode::World world;
      ode::WalkerBodies bodies(world, w, ode::ContactSettings{});
      const InitialPose p = initial_pose(w.genes);
      bodies.set_initial_pose(p.back_leg_angle, p.front_leg_angle, p.hip_height, w.options.initial_push);
      const auto t0 = Clock::now();
      for (long i = 0; i < steps; ++i) {
        using G = ode::WalkerBodies::FootGround;
        bodies.add_ground_contacts(world.contacts(), {G::collide, G::collide}, 0.0);
        dWorldStep(world.id(), s.dt);
        dJointGroupEmpty(world.contacts());
      }
      bare = seconds_since(t0);
    }
    if (runs("plain")) {
      SimSettings previous = s;
      previous.impact_steps = previous.persistent_contacts = false;
      WalkerSim old(w, previous);
      const auto t0 = Clock::now();
      while (old.advance()) {}
      before = seconds_since(t0);
      std::printf("round %d: without impact steps/persistent contacts %.2f us/step (%d steps, %d impacts located)\n", round,
                  1e6 * before / steps, old.steps(), old.located_impacts());
    }
    if (runs("pdw")) {
      WalkerSim sim(w, s);
      const auto t0 = Clock::now();
      while (sim.advance()) {}
      full = seconds_since(t0);
      std::printf("round %d: pdw loop %.2f us/step (%.0f sim-s per wall-s, %d steps walked, %d impacts located)\n", round,
                  1e6 * full / steps, s.max_time / full, sim.steps(), sim.located_impacts());
    }
    if (runs("bare")) std::printf("round %d: bare loop %.2f us/step\n", round, 1e6 * bare / steps);
    if (only == "all")
      std::printf("round %d: ratio to bare: pdw %.3f, without %.3f; pdw to without %.3f\n", round, full / bare, before / bare,
                  full / before);
  }
}
