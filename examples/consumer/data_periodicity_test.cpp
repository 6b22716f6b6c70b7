// A user's test on measured data against the installed pdw: Poincare sections recorded elsewhere
// (here 300 sections of the simplest walker walked with process noise 1e-4, data/), read in one
// call and asserted periodic and stable on their own noise floor, with the multipliers estimated
// by least squares (docs/analysis.md, "Your data in").
#include <gtest/gtest.h>

#include <pdw/analysis/gtest_periodicity.hpp>
#include <pdw/io/data_table_file.hpp>

namespace {

TEST(InstalledPdw, MeasuredSectionsArePeriodicAndStable) {
  EXPECT_TRUE(pdw::analysis::IsPeriodicAndStable(pdw::io::series_from_csv(PDW_EXAMPLE_DATA "/simplest_walker_sections.csv")));
}

TEST(InstalledPdw, MeasuredSectionsHaveTheirEstimatedMultipliers) {
  const auto sections = pdw::io::series_from_csv(PDW_EXAMPLE_DATA "/simplest_walker_sections.csv");
  const auto analysis = pdw::analysis::analyse_sections(sections);
  ASSERT_TRUE(analysis.multipliers.estimate.ok) << analysis.multipliers.estimate.failure;
  // The walker's exact largest multiplier, 0.5891, inside the 95 % bootstrap interval.
  EXPECT_LE(analysis.multipliers.max_modulus_low, 0.5891);
  EXPECT_GE(analysis.multipliers.max_modulus_high, 0.5891);
}

}  // namespace
