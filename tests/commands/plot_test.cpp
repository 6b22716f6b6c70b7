// commands::plot_outputs: the figures of a folder's outputs, and formats, sizes and folders it
// refuses.
#include "commands/plot.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "commands/analyse.hpp"
#include "commands_test_support.hpp"
#include "shared/locked_folder.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::PlotRequest;
using pdw::commands::plot_outputs;

TEST(PlotCommand, AnAnalysisFolderGetsItsFiguresAtTheSizeAsked) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const pdw_test::TestFolder dir("pdw-commands-plot");
  pdw::commands::AnalyseRequest a;
  a.model = "simplest";
  a.out = dir.path();
  pdw::commands::analyse(a);
  PlotRequest r;
  r.dir = dir.path().string();
  r.formats = "svg";
  r.size = "320x240";
  const auto p = plot_outputs(r);
  EXPECT_EQ(p.figures_dir, dir / "figures");
  ASSERT_FALSE(p.drawn.empty());
  EXPECT_TRUE(p.failures.empty());
  for (const auto& d : p.drawn) {
    EXPECT_TRUE(std::filesystem::exists(dir / "figures" / (d.name + ".svg"))) << d.name;
    EXPECT_FALSE(std::filesystem::exists(dir / "figures" / (d.name + ".png"))) << d.name;
  }
}

TEST(PlotCommand, BadFormatsOrSizeAreBadRequestsAndAnEmptyFolderIsUnsuccessful) {
  const pdw_test::TestFolder dir("pdw-commands-plot-empty");
  PlotRequest r;
  r.dir = dir.path().string();
  r.formats = "gif";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { plot_outputs(r); }, "gif"));
  r.formats = "png";
  r.size = "10x10";
  EXPECT_TRUE(pdw_test::IsBadRequest([&] { plot_outputs(r); }, "10x10"));
  r.size = "800x600";
  EXPECT_TRUE(pdw_test::FailsWith([&] { plot_outputs(r); }, pdw::commands::Failure::Kind::unsuccessful, dir.path().string()));
}

// Another pdw writing the folder: refused naming its pid, before a figure is drawn (issue 26,
// probe 2: pdw plot wrote into a folder another command was writing).
TEST(PlotCommand, AFolderAnotherProcessWritesIsRefusedNamingItsPid) {
  const pdw_test::TestFolder dir("pdw-commands-plot-locked");
  pdw::commands::AnalyseRequest a;
  a.model = "simplest";
  a.out = dir.path();
  pdw::commands::analyse(a);
  const pdw_test::LockedFolder held(dir.path());
  PlotRequest r;
  r.dir = dir.path().string();
  try {
    plot_outputs(r);
    ADD_FAILURE() << "no error";
  } catch (const pdw::io::FolderInUse& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by pid " + std::to_string(held.pid())), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "figures"));
}

}  // namespace
