#include "render/video/render_mp4.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "mp4_probe.hpp"
#include "pixel_classes.hpp"
#include "render/video/frame_renderer.hpp"
#include "scene_fixture.hpp"
#include "shared/test_folder.hpp"

namespace pdw::render {
namespace {

namespace fs = std::filesystem;

class RenderMp4Test : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = folder.path();
    settings.width = 160;
    settings.height = 96;
    settings.preset = "ultrafast";
    settings.camera.mode = CameraMode::fixed;
  }
  const pdw_test::TestFolder folder{"pdw-render-mp4-test"};
  fs::path dir;
  RenderSettings settings;
};

TEST_F(RenderMp4Test, OneVideoFramePerSnapshotAtTheClipsRate) {
  const SceneClip clip = testing::fake_clip(23, 30.0);
  long calls = 0, last_done = 0, last_total = 0;
  render_mp4(clip, settings, {{{"pdw_genes", "R=0.2363"}, {"pdw_gait", "steps=1"}}}, dir / "gait.mp4",
             [&](long done, long total) {
               ++calls;
               EXPECT_EQ(done, last_done + 1);
               last_done = done;
               last_total = total;
             });
  EXPECT_EQ(calls, 23);
  EXPECT_EQ(last_total, 23);
  const auto probe = testing::probe_mp4(dir / "gait.mp4", true);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.width, 160);
  EXPECT_EQ(probe.height, 96);
  EXPECT_EQ(probe.decoded_frames, 23);
  EXPECT_NEAR(probe.duration, 23 / 30.0, 1e-6);
  EXPECT_EQ(probe.metadata.at("pdw_genes"), "R=0.2363");
  EXPECT_EQ(probe.metadata.at("pdw_gait"), "steps=1");
  if (renderer_draws()) {
    // The pictures survive encoding: the walker crosses the fixed camera's view to the right.
    ASSERT_EQ(probe.frames.size(), 23u);
    EXPECT_GT(testing::leg_centroid_column(probe.frames.back()), testing::leg_centroid_column(probe.frames.front()) + 10);
  }
  // Only the final file remains: no partial file beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(RenderMp4Test, ANonIntegerFrameRateKeepsTheExactFrameCount) {
  settings.fps = 24.0;
  const SceneClip clip = testing::fake_clip(31, 24.0);
  render_mp4(clip, settings, {}, dir / "gait.mp4");
  const auto probe = testing::probe_mp4(dir / "gait.mp4");
  EXPECT_EQ(probe.decoded_frames, 31);
  EXPECT_NEAR(probe.duration, 31 / 24.0, 1e-6);
}

TEST_F(RenderMp4Test, AClipAtAnotherRateIsRefusedBeforeAnyFile) {
  const SceneClip clip = testing::fake_clip(10, 25.0);
  EXPECT_THROW(render_mp4(clip, settings, {}, dir / "gait.mp4"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(RenderMp4Test, AnEmptyClipOrBadSettingsAreRefusedBeforeAnyFile) {
  EXPECT_THROW(render_mp4(SceneClip{}, settings, {}, dir / "gait.mp4"), std::invalid_argument);
  settings.width = 161;
  EXPECT_THROW(render_mp4(testing::fake_clip(3, 30.0), settings, {}, dir / "gait.mp4"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(RenderMp4Test, AMissingFolderIsAnErrorNamingIt) {
  try {
    render_mp4(testing::fake_clip(3, 30.0), settings, {}, dir / "nope" / "gait.mp4");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope"), std::string::npos) << e.what();
  }
}

TEST_F(RenderMp4Test, AFailureMidwayLeavesNothingUnderTheFinalName) {
  SceneClip clip = testing::fake_clip(12, 30.0);
  // A progress callback that throws stands in for any failure during the render.
  EXPECT_THROW(render_mp4(clip, settings, {}, dir / "gait.mp4",
                          [](long done, long) {
                            if (done == 6) throw std::runtime_error("stop");
                          }),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

// A file size limit (RLIMIT_FSIZE, as a full disk would) makes the muxer's writes fail partway
// through the video: render_mp4 stops there, throws naming the video and leaves no file at all.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    previous_ = ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, previous_);
  }

 private:
  rlimit old_{};
  void (*previous_)(int) = nullptr;
};

TEST_F(RenderMp4Test, AWriteFailureWhileEncodingIsAnErrorAndLeavesNoFile) {
  const SceneClip clip = testing::fake_clip(300, 30.0);
  std::string error;
  long rendered = 0;
  {
    const FileSizeLimit limit(8192);
    try {
      render_mp4(clip, settings, {}, dir / "gait.mp4", [&](long done, long) { rendered = done; });
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  EXPECT_EQ(error, "video " + (dir / "gait.mp4").string() + ": writing the file failed: File too large");
  EXPECT_LT(rendered, 300) << "the failure was noticed only after the last frame";
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace pdw::render

namespace pdw::render {
namespace {

TEST_F(RenderMp4Test, PreflightChecksWithoutLeavingAFile) {
  EXPECT_NO_THROW(preflight_mp4(dir / "gait.mp4", settings));
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(preflight_mp4(dir / "nope" / "gait.mp4", settings), std::runtime_error);
  settings.preset = "sluggish";
  EXPECT_THROW(preflight_mp4(dir / "gait.mp4", settings), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace pdw::render

namespace pdw::render {
namespace {

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(RenderMp4Test, TheSameClipGivesTheSameFile) {
  const SceneClip clip = testing::fake_clip(15, 30.0);
  settings.preset = "veryfast";  // frame threads and lookahead on
  render_mp4(clip, settings, {{{"k", "v"}}}, dir / "a.mp4");
  render_mp4(clip, settings, {{{"k", "v"}}}, dir / "b.mp4");
  const std::string a = file_bytes(dir / "a.mp4"), b = file_bytes(dir / "b.mp4");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "sizes " << a.size() << " and " << b.size();
}

}  // namespace
}  // namespace pdw::render
