#include "render/plot/plot_directory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "render/plot/gnuplot_text.hpp"
#include "plot_test_support.hpp"

namespace pdw::plot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

#define REQUIRE_GNUPLOT() \
  if (!test::gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH (install gnuplot-nox)"

PlotOptions small() {
  PlotOptions o;
  o.figure.size = {400, 300};
  return o;
}

TEST(PlotDirectory, DrawsEveryFigureAsValidPngAndSvgWhoseScriptsReRun) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_fixture_outputs(dir.path());
  const PlotResult report = plot_directory(dir.path(), small());
  EXPECT_EQ(report.figures_dir, dir.path() / "figures");
  ASSERT_EQ(report.drawn.size(), 14u);
  EXPECT_TRUE(report.skipped.empty());
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  EXPECT_EQ(report.written_files().size(), 14u * 4);
  for (const auto& d : report.drawn) {
    ASSERT_EQ(d.images.size(), 2u) << d.name;
    const auto size = test::png_size(d.images[0]);
    ASSERT_TRUE(size) << d.images[0];
    EXPECT_EQ(size->width, 400u) << d.name;
    EXPECT_EQ(size->height, 300u) << d.name;
    const std::string svg = test::read_text(d.images[1]);
    EXPECT_THAT(svg, HasSubstr("width=\"400\" height=\"300\"")) << d.name;
    EXPECT_THAT(svg, HasSubstr("</svg>")) << d.name;
    EXPECT_TRUE(fs::exists(d.data)) << d.name;
  }
  // `cd DIR/figures && gnuplot NAME.gp` re-draws a figure without a word on stderr.
  for (const char* name : {"return_map_theta_prime", "phase_knees", "evolution_fitness", "bifurcation", "multipliers"}) {
    const fs::path script = report.figures_dir / (std::string(name) + ".gp");
    fs::remove(report.figures_dir / (std::string(name) + ".png"));
    const GnuplotRun run = run_gnuplot(script);
    EXPECT_EQ(run.exit_status, 0) << name << ": " << run.stderr_text;
    EXPECT_EQ(run.stderr_text, "") << name;
    EXPECT_TRUE(test::png_size(report.figures_dir / (std::string(name) + ".png"))) << name;
  }
}

// gnuplot killed halfway through its third figure, with half a PNG written: that figure fails,
// naming gnuplot's exit status, its half image is removed, and every other figure is drawn.
TEST(PlotDirectory, GnuplotDyingMidwayFailsThatFigureOnlyAndLeavesNoHalfImage) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_fixture_outputs(dir.path());
  const fs::path fake = dir.path() / "dying-gnuplot";
  test::write_text(fake,
                   "#!/bin/sh\n"
                   "count=$(cat \"" + (dir.path() / "calls").string() + "\" 2>/dev/null || echo 0)\n"
                   "echo $((count + 1)) > \"" + (dir.path() / "calls").string() + "\"\n"
                   "if [ \"$count\" = 2 ]; then printf '\\211PNG half' > \"${1%.gp}.png\"; kill -9 $$; fi\n"
                   "exec gnuplot \"$@\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  PlotOptions options = small();
  options.runner.gnuplot = fake.string();
  const PlotResult report = plot_directory(dir.path(), options);
  ASSERT_EQ(report.failures.size(), 1u);
  EXPECT_THAT(report.failures[0], HasSubstr("gnuplot failed (exit status 137)"));
  EXPECT_EQ(report.drawn.size(), 13u);  // the fixture's 14 figures but the failed one
  const std::string failed = report.failures[0].substr(0, report.failures[0].find(':'));
  EXPECT_FALSE(fs::exists(report.figures_dir / (failed + ".png"))) << failed;
  EXPECT_FALSE(fs::exists(report.figures_dir / (failed + ".svg"))) << failed;
  for (const auto& d : report.drawn)
    for (const auto& image : d.images) EXPECT_TRUE(fs::file_size(image) > 0) << image;
}

TEST(PlotDirectory, OnlyTheAskedFormatsAndFiguresWhoseInputsExist) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_fixture_outputs(dir.path());
  fs::remove(dir.path() / "trajectory.csv");
  fs::remove(dir.path() / "evolution.csv");
  fs::remove(dir.path() / "sweep.json");
  PlotOptions o = small();
  o.figure.formats = {Format::svg};
  o.figures_dir = dir.path() / "elsewhere";
  const PlotResult report = plot_directory(dir.path(), o);
  ASSERT_EQ(report.drawn.size(), 6u);  // four return maps, step period, step length
  EXPECT_EQ(report.skipped, (std::vector<std::string>{"hip height, phase portraits: no trajectory.csv",
                                                      "evolution: no evolution.csv",
                                                      "bifurcation, multipliers: no sweep.json"}));
  for (const auto& d : report.drawn) {
    ASSERT_EQ(d.images.size(), 1u);
    EXPECT_EQ(d.images[0].parent_path(), dir.path() / "elsewhere");
    EXPECT_EQ(d.images[0].extension(), ".svg");
    EXPECT_FALSE(fs::exists(dir.path() / "elsewhere" / (d.name + ".png")));
  }
}

TEST(PlotDirectory, AFigureGnuplotFailsOnIsListedAndTheOthersStillRun) {
  test::TempDir dir;
  test::write_fixture_outputs(dir.path());
  fs::remove(dir.path() / "return_map.csv");
  fs::remove(dir.path() / "trajectory.csv");
  fs::remove(dir.path() / "gait.json");
  fs::remove(dir.path() / "sweep.json");
  PlotOptions o = small();
  o.runner.gnuplot = "false";  // starts, exits 1 like a gnuplot that rejects its script
  const PlotResult report = plot_directory(dir.path(), o);
  EXPECT_TRUE(report.drawn.empty());
  ASSERT_EQ(report.failures.size(), 2u);
  EXPECT_THAT(report.failures[0], HasSubstr("evolution_fitness: gnuplot failed (exit status 1)"));
  EXPECT_THAT(report.failures[1], HasSubstr("evolution_steps: gnuplot failed (exit status 1)"));
  EXPECT_FALSE(fs::exists(dir.path() / "figures" / "evolution_fitness.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "figures" / "evolution_fitness.gp"));  // kept for debugging
}

// One bad input fails only its own figures: a malformed trajectory.csv fails the hip height and
// phase portraits (named, with the file and line), a 300-character coordinate name is cut to a
// valid file name, and every other figure is drawn.
TEST(PlotDirectory, AMalformedInputFailsOnlyItsFiguresAndALongNameStillGivesAFile) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_fixture_outputs(dir.path());
  test::write_text(dir.path() / "trajectory.csv", "t,hip_z\n0,0.9\n0.01,0.9,7\n");
  const std::string long_name(300, 'q');
  test::write_text(dir.path() / "return_map.csv", "n,transient,period_n,period_n1," + long_name + "_n," + long_name +
                                                    "_n1\n0,1,1,2,3,4\n1,0,2,3,4,5\n");
  fs::remove(dir.path() / "gait.json");  // its coordinates are theta, theta', phi: take them from the header
  const PlotResult report = plot_directory(dir.path(), small());
  ASSERT_EQ(report.failures.size(), 1u);
  EXPECT_EQ(report.failures[0], "hip height, phase portraits: " + (dir.path() / "trajectory.csv").string() +
                                    ":3: 3 fields, but the header has 2");
  std::vector<std::string> drawn;
  for (const auto& d : report.drawn) drawn.push_back(d.name);
  EXPECT_THAT(drawn, ::testing::Contains("return_map_" + std::string(file_stem_max, 'q')));
  EXPECT_THAT(drawn, ::testing::Contains("evolution_fitness"));
  EXPECT_THAT(drawn, ::testing::Contains("bifurcation"));
  for (const auto& d : report.drawn)
    for (const auto& image : d.images) EXPECT_TRUE(test::png_size(image) || fs::file_size(image) > 0) << image;
}

TEST(PlotDirectory, NothingFoundIsAClearError) {
  test::TempDir dir;
  test::write_text(dir.path() / "unrelated.txt", "x");
  try {
    plot_directory(dir.path());
    FAIL() << "no error";
  } catch (const NothingToPlot& e) {
    EXPECT_THAT(e.what(), HasSubstr(dir.path().string()));
    EXPECT_THAT(e.what(), HasSubstr("gait.json, return_map.csv, trajectory.csv, events.csv, evolution.csv, sweep.json"));
  }
  EXPECT_THROW(plot_directory(dir.path() / "missing"), NothingToPlot);
  EXPECT_FALSE(fs::exists(dir.path() / "figures"));
}

// A figure drawn in 0.4 ms is listed with its time, not "(0 ms)".
TEST(PlotDirectory, TheListingShowsATinyDrawingTimeWithItsDigits) {
  PlotResult r;
  r.drawn.push_back({"fig", "dir/fig.gp", "dir/fig.dat", {"dir/fig.png"}, 0.0004, ""});
  EXPECT_EQ(r.listing(), "  fig  fig.png  fig.gp  (0.0004 s)\n");
}

}  // namespace
}  // namespace pdw::plot
