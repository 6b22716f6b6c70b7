#include "render/plot/gnuplot_runner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plot_test_support.hpp"
#include "render/plot/figure_builder.hpp"

namespace pdw::plot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

#define REQUIRE_GNUPLOT() \
  if (!test::gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH (install gnuplot-nox)"

Figure awkward_figure(int width, int height) {
  FigureOptions o;
  o.size = {width, height};
  FigureBuilder b("awkward", "escaping check", o);
  b.title(R"(it's "q" \ @x ^2 a_b & {c} `echo no`)");
  b.xlabel("x & y");
  const int k = b.add_block("x y", {{0, 1, 2}, {1, 0, 1}});
  b.plot("data " + index(k) + " using 1:2 with lines title 'a_b^c'");
  return b.finish();
}

TEST(DrawFigure, WritesPngOfTheAskedSizeSvgAndTheScriptBesideItsData) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  const DrawnFigure d = draw_figure(awkward_figure(333, 222), dir.path() / "figs");
  EXPECT_EQ(d.script, dir.path() / "figs" / "awkward.gp");
  EXPECT_EQ(d.data, dir.path() / "figs" / "awkward.dat");
  ASSERT_EQ(d.images.size(), 2u);
  const auto size = test::png_size(d.images[0]);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 333u);
  EXPECT_EQ(size->height, 222u);
  const std::string svg = test::read_text(d.images[1]);
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("width=\"333\" height=\"222\""));
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  EXPECT_EQ(d.warnings, "");
}

TEST(DrawFigure, AwkwardTitlesReachTheImageExactly) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  const DrawnFigure d = draw_figure(awkward_figure(320, 240), dir.path());
  const std::string svg = test::read_text(dir.path() / "awkward.svg");
  // As typed, XML-escaped by the SVG terminal: no macro, no command substitution, no markup.
  EXPECT_THAT(svg, HasSubstr(R"(<text>it's "q" \ @x ^2 a_b &amp; {c} `echo no`</text>)"));
  EXPECT_THAT(svg, HasSubstr("<text>x &amp; y</text>"));
  EXPECT_THAT(svg, HasSubstr("<text>a_b^c</text>"));
}

TEST(RunGnuplot, TheWrittenScriptReRunsFromItsFolderAndFromAnywhere) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  const DrawnFigure d = draw_figure(awkward_figure(320, 240), dir.path() / "figs");
  for (const auto& image : d.images) fs::remove(image);
  const GnuplotRun again = run_gnuplot(d.script);  // runs in the script's folder
  EXPECT_EQ(again.exit_status, 0) << again.stderr_text;
  EXPECT_EQ(again.stderr_text, "");
  EXPECT_TRUE(test::png_size(d.images[0]));
  // A user elsewhere: `gnuplot DIR/figs/awkward.gp` finds the data and rewrites the images in DIR/figs.
  for (const auto& image : d.images) fs::remove(image);
  fs::create_directories(dir.path() / "elsewhere");
  RunnerOptions elsewhere;
  elsewhere.working_dir = dir.path() / "elsewhere";
  const GnuplotRun from_elsewhere = run_gnuplot(d.script, elsewhere);
  EXPECT_EQ(from_elsewhere.exit_status, 0) << from_elsewhere.stderr_text;
  EXPECT_TRUE(test::png_size(d.images[0]));
  EXPECT_TRUE(fs::exists(d.images[1]));
  EXPECT_TRUE(fs::is_empty(dir.path() / "elsewhere"));
}

TEST(RunGnuplot, AFailingScriptReportsExitStatusAndStderr) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_text(dir.path() / "bad.gp", "plot sin(x) with nonsense\n");
  const GnuplotRun run = run_gnuplot(dir.path() / "bad.gp");
  EXPECT_NE(run.exit_status, 0);
  EXPECT_THAT(run.stderr_text, HasSubstr("bad.gp"));
}

TEST(DrawFigure, GnuplotFailureIsAnErrorWithItsMessage) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  FigureBuilder b("broken", "d", FigureOptions{});
  b.add_block("x", {{1}});
  b.plot("data index 0 using 1:2 with nonsense");
  try {
    draw_figure(b.finish(), dir.path());
    FAIL() << "no error";
  } catch (const GnuplotError& e) {
    EXPECT_THAT(e.what(), HasSubstr("exit status"));
    EXPECT_THAT(e.what(), HasSubstr("broken.gp"));
  }
  EXPECT_FALSE(fs::exists(dir.path() / "broken.png"));
}

// A gnuplot that dies midway (killed, out of memory) after writing one image whole and the start
// of the other: an error naming the exit status and the script, and neither image left behind
// to pass for output; the script and its data stay for debugging.
TEST(DrawFigure, GnuplotDyingMidwayLeavesNoImage) {
  test::TempDir dir;
  const fs::path fake = dir.path() / "dying-gnuplot";
  test::write_text(fake,
                   "#!/bin/sh\n"
                   "printf '<svg width=\"640\" height=\"480\"></svg>\\n' > midway.svg\n"
                   "printf '\\211PNG\\r\\n\\032\\n' > midway.png\n"
                   "echo 'drawing midway.png' >&2\n"
                   "kill -KILL $$\n");
  fs::permissions(fake, fs::perms::owner_all);
  FigureBuilder b("midway", "d", FigureOptions{});
  b.add_block("x y", {{0, 1}, {1, 2}});
  b.plot("data index 0 using 1:2 with lines notitle");
  RunnerOptions dying;
  dying.gnuplot = fake.string();
  try {
    draw_figure(b.finish(), dir.path() / "figs", dying);
    FAIL() << "no error";
  } catch (const GnuplotError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot failed (exit status 137)"));  // 128 + SIGKILL
    EXPECT_THAT(e.what(), HasSubstr((dir.path() / "figs" / "midway.gp").string()));
    EXPECT_THAT(e.what(), HasSubstr("drawing midway.png"));
  }
  EXPECT_FALSE(fs::exists(dir.path() / "figs" / "midway.png"));
  EXPECT_FALSE(fs::exists(dir.path() / "figs" / "midway.svg"));
  EXPECT_TRUE(fs::exists(dir.path() / "figs" / "midway.gp"));
  EXPECT_TRUE(fs::exists(dir.path() / "figs" / "midway.dat"));
}

TEST(DrawFigure, StaleImagesAreRemovedBeforeDrawing) {
  REQUIRE_GNUPLOT();
  test::TempDir dir;
  test::write_text(dir.path() / "awkward.png", "old");
  FigureOptions svg_only;
  svg_only.formats = {Format::svg};
  FigureBuilder b("awkward", "d", svg_only);
  b.add_block("x", {{1}, {2}});
  b.plot("data index 0 using 1:2 with points notitle");
  const DrawnFigure d = draw_figure(b.finish(), dir.path());
  ASSERT_EQ(d.images.size(), 1u);
  EXPECT_EQ(d.images[0].extension(), ".svg");
  EXPECT_TRUE(fs::exists(dir.path() / "awkward.png"));  // not one of this figure's formats: kept
}

TEST(RunGnuplot, MissingGnuplotNamesThePackageToInstall) {
  test::TempDir dir;
  test::write_text(dir.path() / "x.gp", "print 1\n");
  RunnerOptions options;
  options.gnuplot = "pdw-no-such-gnuplot";
  try {
    run_gnuplot(dir.path() / "x.gp", options);
    FAIL() << "no error";
  } catch (const GnuplotMissing& e) {
    EXPECT_THAT(e.what(), HasSubstr("pdw-no-such-gnuplot"));
    EXPECT_THAT(e.what(), HasSubstr("gnuplot-nox"));
  }
}

}  // namespace
}  // namespace pdw::plot
