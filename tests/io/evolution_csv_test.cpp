// evolution.csv: exact header and rows, the same whatever the thread count.
#include "io/evolution_csv.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "ga/algorithm.hpp"
#include "ga/thread_evaluator.hpp"
#include "ga/test_problems.hpp"

namespace pdw::io {
namespace {

TEST(EvolutionCsv, HeaderAndRowsAreExactAndDeterministic) {
  ga::GaState state;
  state.metric_names = {"steps", "distance"};
  state.outcome_names = {"walking", "fell", "exception"};
  ga::GenerationStats row;
  row.generation = 12;
  row.stage = 1;
  row.stage_name = "two, steps";
  row.best = 0.1;
  row.mean = -std::numeric_limits<double>::infinity();
  row.std = std::numeric_limits<double>::quiet_NaN();
  row.best_metrics = {9, 3.25};
  row.outcome_counts = {60, 38, 2};
  row.failures = 2;
  row.evaluations = 81;
  row.total_evaluations = 1081;
  row.advanced = true;
  state.history = {row};
  EXPECT_EQ(evolution_csv(state),
            "generation,stage,stage_name,best,mean,std,best_steps,best_distance,evaluations,total_evaluations,"
            "failures,outcome_walking,outcome_fell,outcome_exception,advanced\n"
            "12,1,\"two, steps\",0.10000000000000001,-inf,nan,9,3.25,81,1081,2,60,38,2,1\n");
}

// A stage name a spreadsheet would run as a formula is written as text (a leading apostrophe); a
// name with a line break or a comma is quoted, a prefixed column's whole cell (RFC 4180: it was
// best_"a,b").
TEST(EvolutionCsv, NamesThatReadAsFormulasAreWrittenAsText) {
  ga::GaState state;
  state.metric_names = {"=steps", "a,b"};
  state.outcome_names = {"walking"};
  ga::GenerationStats row;
  row.stage_name = "=HYPERLINK(\"http://x\")";
  row.best_metrics = {1, 2};
  row.outcome_counts = {1};
  state.history = {row};
  row.stage_name = "walk\nfast";
  state.history.push_back(row);
  row.stage_name = "@SUM(A1)";
  state.history.push_back(row);
  const std::string csv = evolution_csv(state);
  EXPECT_EQ(csv.rfind("generation,stage,stage_name,best,mean,std,best_=steps,\"best_a,b\",evaluations,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n0,0,\"'=HYPERLINK(\"\"http://x\"\")\","), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,0,\"walk\nfast\","), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,0,'@SUM(A1),"), std::string::npos) << csv;
}

TEST(EvolutionCsv, SameRunSameCsvWhateverTheThreads) {
  ga::testing::Rastrigin p(4);
  ga::GaSettings s;
  s.population = 24;
  s.generations = 15;
  ga::ThreadEvaluator one(p, 1), two(p, 2);
  EXPECT_EQ(evolution_csv(ga::run(p, s, 5, one)), evolution_csv(ga::run(p, s, 5, two)));
}

}  // namespace
}  // namespace pdw::io
