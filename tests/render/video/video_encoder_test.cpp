#include "render/video/video_encoder.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <vector>

#include "mp4_probe.hpp"
#include "shared/test_folder.hpp"

namespace pdw::render {
namespace {

namespace fs = std::filesystem;

// A folder of the test's own (mkdtemp), removed when it goes.
using Folder = pdw_test::TestFolder;

std::vector<std::uint8_t> gradient(int w, int h, int shift) {
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = px.data() + (std::size_t(y) * w + x) * 4;
      p[0] = std::uint8_t(x + shift);
      p[1] = std::uint8_t(y);
      p[2] = 128;
      p[3] = 255;
    }
  return px;
}

TEST(VideoEncoder, WritesPlayableH264WithTheExactFrameCountSizeAndDuration) {
  const Folder folder("pdw-render-test-encoder");
  const fs::path& dir = folder.path();
  const fs::path out = dir / "clip.mp4";
  EncoderSettings s{96, 64, 30.0, "ultrafast", 23};
  {
    VideoEncoder enc(out, s, {{{"pdw_walker", "test"}, {"pdw_steps", "3"}}});
    EXPECT_FALSE(fs::exists(out)) << "nothing under the final name before finish()";
    for (int i = 0; i < 17; ++i) enc.add_frame(gradient(96, 64, 3 * i).data());
    enc.finish();
  }
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(partial_path_for(out)));
  const auto probe = testing::probe_mp4(out);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.width, 96);
  EXPECT_EQ(probe.height, 64);
  EXPECT_EQ(probe.decoded_frames, 17);
  EXPECT_NEAR(probe.duration, 17 / 30.0, 1e-6);
  EXPECT_NEAR(probe.fps, 30.0, 1e-9);
  EXPECT_EQ(probe.metadata.at("pdw_walker"), "test");
  EXPECT_EQ(probe.metadata.at("pdw_steps"), "3");
}

// The RGBA -> yuv420p conversion keeps each colour (channel order, BT.601 coefficients, limited
// range: a swapped R and B moves the coloured blocks by 40 levels or more, full-range coding by 4 to 10),
// and the stream's tags say how it was coded.  Flat 16x16 blocks, so chroma subsampling is exact.
TEST(VideoEncoder, ColoursSurviveTheRoundTripAndTheTagsSayHowTheyWereCoded) {
  const Folder folder("pdw-render-test-colours");
  const fs::path out = folder.path() / "colours.mp4";
  const std::uint8_t colours[4][3] = {{200, 60, 40}, {50, 160, 90}, {60, 80, 200}, {128, 128, 128}};
  const int w = 64, h = 16;
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = px.data() + (std::size_t(y) * w + x) * 4;
      for (int k = 0; k < 3; ++k) p[k] = colours[x / 16][k];
      p[3] = 255;
    }
  {
    VideoEncoder enc(out, {w, h, 30.0, "ultrafast", 0}, {});  // crf 0: lossless, only the conversion's error
    for (int i = 0; i < 3; ++i) enc.add_frame(px.data());
    enc.finish();
  }
  const auto probe = testing::probe_mp4(out, true);
  EXPECT_EQ(probe.color_space, "smpte170m");
  EXPECT_EQ(probe.color_range, "tv");
  EXPECT_EQ(probe.chroma_location, "center");
  ASSERT_EQ(probe.frames.size(), 3u);
  for (int b = 0; b < 4; ++b)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(int(probe.frames[2].pixel(16 * b + 8, 8)[k]), int(colours[b][k]), 3) << "block " << b << " channel " << k;
}

// A name with a colon is a file, not a libav URL ("x:y.mp4" was "Protocol not found"), and a link
// planted under the partial file's name is removed, never written through: its target keeps its
// content, and the video lands under its own name.
TEST(VideoEncoder, AColonInTheNameIsAFileAndAPlantedLinkIsNotFollowed) {
  const Folder folder("pdw-render-test-names");
  const fs::path& dir = folder.path();
  const fs::path out = dir / "x:y.mp4";
  std::FILE* victim = std::fopen((dir / "victim").c_str(), "w");
  std::fputs("precious", victim);
  std::fclose(victim);
  fs::create_symlink(dir / "victim", partial_path_for(out));
  {
    VideoEncoder enc(out, {32, 32, 30.0, "ultrafast", 23}, {});
    for (int i = 0; i < 3; ++i) enc.add_frame(gradient(32, 32, i).data());
    enc.finish();
  }
  EXPECT_EQ(fs::file_size(dir / "victim"), 8u);
  EXPECT_FALSE(fs::exists(fs::symlink_status(partial_path_for(out))));
  fs::copy_file(out, dir / "plain.mp4");  // the probe opens by URL too
  EXPECT_EQ(testing::probe_mp4(dir / "plain.mp4").decoded_frames, 3);
}

TEST(VideoEncoder, FaststartPutsTheIndexBeforeTheData) {
  const Folder folder("pdw-render-test-faststart");
  const fs::path& dir = folder.path();
  const fs::path out = dir / "clip.mp4";
  {
    VideoEncoder enc(out, {64, 48, 25.0, "ultrafast", 30}, {});
    for (int i = 0; i < 5; ++i) enc.add_frame(gradient(64, 48, i).data());
    enc.finish();
  }
  std::FILE* f = std::fopen(out.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::vector<char> head(4096);
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  const std::string s(head.begin(), head.end());
  const auto moov = s.find("moov"), mdat = s.find("mdat");
  ASSERT_NE(moov, std::string::npos);
  EXPECT_TRUE(mdat == std::string::npos || moov < mdat);
}

TEST(VideoEncoder, AnUnfinishedEncoderLeavesNoFile) {
  const Folder folder("pdw-render-test-unfinished");
  const fs::path& dir = folder.path();
  const fs::path out = dir / "clip.mp4";
  {
    VideoEncoder enc(out, {64, 48, 30.0, "ultrafast", 23}, {});
    enc.add_frame(gradient(64, 48, 0).data());
    EXPECT_TRUE(fs::exists(partial_path_for(out)));
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoder, BadInputsFailBeforeAnyFrameNamingTheProblem) {
  const Folder folder("pdw-render-test-bad");
  const fs::path& dir = folder.path();
  auto message = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] { VideoEncoder(dir / "missing" / "x.mp4", {64, 48, 30.0, "veryfast", 23}, {}); })
                .find("does not exist"),
            std::string::npos);
  EXPECT_NE(message([&] { VideoEncoder(dir / "x.mp4", {64, 48, 30.0, "sluggish", 23}, {}); }).find("sluggish"),
            std::string::npos);
  EXPECT_NE(message([&] { VideoEncoder(dir / "x.mp4", {65, 48, 30.0, "veryfast", 23}, {}); }).find("even"),
            std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoEncoder, AnUnwritableFolderFailsBeforeAnyFrame) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write anywhere";
  const Folder folder("pdw-render-test-readonly");
  const fs::path& dir = folder.path();
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(VideoEncoder(dir / "x.mp4", {64, 48, 30.0, "veryfast", 23}, {}), std::runtime_error);
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace pdw::render
