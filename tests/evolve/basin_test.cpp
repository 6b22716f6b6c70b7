// The basin of a walker's start in the exact model: the walker's own start converges onto its
// orbit (that is where the orbit was found), a start with no push at all does not walk there, and
// a walker with no orbit, or an empty grid, is an error.
#include <gtest/gtest.h>

#include <string>

#include "evolve/basin.hpp"
#include "io/walker_file.hpp"
#include "shared/shipped_walker.hpp"

namespace pdw::evolve {
namespace {

TEST(Basin, TheWalkersOwnStartConvergesAndTheGridIsThetaMajor) {
  const Walker w = pdw_test::load_shipped_walker("slope0.05-push.json", true);  // theta 0.5967, push 0.3106
  BasinSettings s;
  s.thetas = {0.3, w.genes.theta};
  s.pushes = {0.0, w.options.initial_push};
  s.threads = 2;
  const Basin b = measure_basin(w, s);
  EXPECT_EQ(b.period, 1);
  ASSERT_EQ(b.orbit.size(), 1u);
  EXPECT_LT(b.max_multiplier, 1.0);
  ASSERT_EQ(b.cells.size(), 4u);
  const BasinCell& own = b.cells[3];
  EXPECT_EQ(own.theta, w.genes.theta);
  EXPECT_EQ(own.push, w.options.initial_push);
  EXPECT_EQ(own.outcome, BasinOutcome::converged) << own.distance << " " << own.failure;
  EXPECT_LE(own.distance, s.tolerance);
  EXPECT_EQ(b.cells[1].theta, 0.3);
  EXPECT_EQ(b.cells[1].push, w.options.initial_push);
  // From rest at 0.3 rad the walker does not reach its gait (docs/certify.md's basin).
  EXPECT_NE(b.cells[0].outcome, BasinOutcome::converged);
  // The same cells on one thread.
  s.threads = 1;
  const Basin one = measure_basin(w, s);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.cells[i].outcome, b.cells[i].outcome);
    EXPECT_EQ(one.cells[i].steps, b.cells[i].steps);
  }
}

TEST(Basin, NoOrbitOrAnEmptyGridIsAnError) {
  BasinSettings s;
  s.thetas = {0.3};
  s.pushes = {0.0};
  EXPECT_THROW(measure_basin(pdw_test::load_shipped_walker("counterexamples/paper-table1.json", true), s), std::runtime_error);  // falls after 2 steps
  s.pushes.clear();
  EXPECT_THROW(measure_basin(pdw_test::load_shipped_walker("slope0.05-push.json", true), s), std::invalid_argument);
  // More starts than max_basin_starts: refused before the orbit is looked for (issue 26, probe 6).
  s.thetas.assign(1001, 0.3);
  s.pushes.assign(1000, 0.0);
  try {
    measure_basin(pdw_test::load_shipped_walker("slope0.05-push.json", true), s);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "basin: theta x push: 1001 x 1000 values give 1.001e+06 starts, more than the limit of "
                                     "1000000: use a larger STEP or a shorter range");
  }
  EXPECT_FALSE(basin_grid_problem(1000, 1000));
}

}  // namespace
}  // namespace pdw::evolve
