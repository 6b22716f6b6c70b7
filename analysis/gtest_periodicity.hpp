#pragma once
// GoogleTest assertions on a gait, for users' own tests (header-only; include after gtest):
//   EXPECT_TRUE(pdw::analysis::IsPeriodicAndStable(series, &stride_map));
//   EXPECT_TRUE(pdw::analysis::HasPeriod(series, 2));
//   EXPECT_TRUE(pdw::analysis::IsPeriodicAndStable(pdw::io::series_from_csv("my_walker.csv")));  // measured data
// Measured sections (MeasuredSections, data_analysis.hpp) are judged with the noise floor estimated
// from the data and multipliers estimated by least squares (stable: the whole bootstrap interval of
// the largest modulus inside the unit circle).
// On failure the message carries the verdict's reasons (fell at step 7, period 2, multiplier ...).

#include <gtest/gtest.h>

#include "analysis/data_analysis.hpp"
#include "analysis/verdict.hpp"

namespace pdw::analysis {

inline ::testing::AssertionResult IsPeriodicAndStable(const GaitAnalysis& report) {
  const PeriodicityVerdict v = judge(report);
  if (v.periodic_and_stable()) return ::testing::AssertionSuccess() << v.explanation();
  return ::testing::AssertionFailure() << "gait is not periodic and stable: " << v.explanation();
}

inline ::testing::AssertionResult IsPeriodicAndStable(const GaitSeries& series, const StrideMap* map = nullptr,
                                                      const AnalysisSettings& settings = {}) {
  return IsPeriodicAndStable(analyse_gait(series, map, settings));
}

inline ::testing::AssertionResult IsPeriodicAndStable(const DataAnalysis& analysis) {
  if (analysis.verdict.periodic_and_stable()) return ::testing::AssertionSuccess() << analysis.verdict.explanation();
  return ::testing::AssertionFailure() << "gait is not periodic and stable: " << analysis.verdict.explanation();
}

inline ::testing::AssertionResult IsPeriodicAndStable(const MeasuredSections& sections,
                                                      const DataAnalysisSettings& settings = {}) {
  const int needed = sections_needed(sections, settings);
  if (static_cast<int>(sections.sections.size()) < needed)
    return ::testing::AssertionFailure() << "gait is not periodic and stable: " << sections.sections.size()
                                         << " sections, the analysis needs at least " << needed;
  return IsPeriodicAndStable(analyse_sections(sections, settings));
}

inline ::testing::AssertionResult HasPeriod(const MeasuredSections& sections, int period,
                                            const DataAnalysisSettings& settings = {}) {
  const DataAnalysis d = analyse_sections(sections, settings);
  if (d.gait.outcome == GaitOutcome::periodic && d.gait.period == period)
    return ::testing::AssertionSuccess() << d.verdict.explanation();
  return ::testing::AssertionFailure() << "expected period " << period << ": " << d.verdict.explanation();
}

inline ::testing::AssertionResult HasPeriod(const GaitSeries& series, int period,
                                            const AnalysisSettings& settings = {}) {
  const PeriodicityVerdict v = periodicity_verdict(series, nullptr, settings);
  if (v.outcome == GaitOutcome::periodic && v.period == period)
    return ::testing::AssertionSuccess() << v.explanation();
  return ::testing::AssertionFailure() << "expected period " << period << ": " << v.explanation();
}

}  // namespace pdw::analysis
