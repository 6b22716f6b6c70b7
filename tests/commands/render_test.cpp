// commands::render_walker: the size, camera and outputs checked before the simulation, and a
// short clip written with its progress and what it wrote reported to the caller.
#if defined(PDW_HAS_RENDER)
#include "commands/render.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "commands_test_support.hpp"
#include "shared/test_folder.hpp"

namespace {

using pdw::commands::RenderRequest;
using pdw::commands::render_walker;
using pdw_test::IsBadRequest;

RenderRequest clip(const std::filesystem::path& mp4) {
  RenderRequest r;
  r.walker.file = pdw_test::walkers + "slope0.05-push.json";
  r.size = "160x120";
  r.job.seconds = 0.5;
  r.job.mp4 = mp4.string();
  return r;
}

TEST(RenderCommand, AShortClipIsWrittenWithItsProgress) {
  const pdw_test::TestFolder dir("pdw-commands-render");
  long last_done = -1, last_total = -1;
  std::ostringstream wrote, simulated;
  pdw::commands::VideoOutput output{[&](const std::string&) {
                                      return [&](long done, long total) { last_done = done, last_total = total; };
                                    },
                                    &wrote, &simulated};
  render_walker(clip(dir / "gait.mp4"), output);
  EXPECT_TRUE(std::filesystem::exists(dir / "gait.mp4"));
  EXPECT_GT(std::filesystem::file_size(dir / "gait.mp4"), 0u);
  EXPECT_GT(last_total, 0);
  EXPECT_EQ(last_done, last_total);
  EXPECT_NE(wrote.str().find((dir / "gait.mp4").string()), std::string::npos) << wrote.str();
}

TEST(RenderCommand, SizeCameraAndSettingsAreCheckedBeforeTheWalkerIsRead) {
  RenderRequest r = clip("/nonexistent-folder/gait.mp4");
  r.walker.file = "/nonexistent/walker.json";
  r.size = "10x";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "--size 10x: expected WIDTHxHEIGHT, e.g. 1280x720"));
  r.size = "160x120";
  r.camera = "side";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "--camera side: expected follow or fixed"));
  r.camera = "fixed";
  r.size = "0x0";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "render setting width = 0"));
  r.size = "160x120";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "/nonexistent-folder"));  // the output, before the walker
  const pdw_test::TestFolder dir("pdw-commands-render-bad");
  r.job.mp4 = (dir / "gait.mp4").string();
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "/nonexistent/walker.json"));  // then the walker file
}

}  // namespace
#endif  // PDW_HAS_RENDER
