// commands::render_walker: the size, camera and outputs checked before the simulation, and a
// short clip written with its progress and what it wrote reported to the caller.  A mechanism file
// (the compass gait) drawn by the exact model: its MP4 frame by frame, its frames' times, its
// filmstrip's ends on the exact model's heel strikes.
#if defined(PDW_HAS_RENDER)
#include "commands/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands/video_models.hpp"
#include "commands_test_support.hpp"
#include "mp4_probe.hpp"
#include "render/video/filmstrip.hpp"
#include "shared/locked_folder.hpp"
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

// PNG frames into a folder an earlier, longer render wrote (issue 26, probe 4): the folder then
// holds this render's 30 frames only, not frames 30..59 of the other; files not named as frames stay.
TEST(RenderCommand, FramesReplaceAnEarlierRendersFramesAndNothingElse) {
  const pdw_test::TestFolder dir("pdw-commands-render-frames");
  std::filesystem::create_directories(dir / "frames");
  for (int k = 0; k < 60; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    std::ofstream(dir / "frames" / name) << "an earlier frame";
  }
  std::ofstream(dir / "frames" / "frame_notes.txt") << "the user's";
  RenderRequest r = clip(dir / "gait.mp4");
  r.job.mp4.clear();
  r.job.seconds = 1.0;  // 30 frames at 30 fps
  r.job.frames_dir = (dir / "frames").string();
  render_walker(r);
  std::vector<std::string> frames;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames"))
    if (e.path().filename() != pdw::io::folder_lock_name) frames.push_back(e.path().filename().string());
  std::sort(frames.begin(), frames.end());
  ASSERT_EQ(frames.size(), 31u);
  EXPECT_EQ(frames.front(), "frame_000000.png");
  EXPECT_EQ(frames[29], "frame_000029.png");
  EXPECT_EQ(frames.back(), "frame_notes.txt");
  EXPECT_GT(std::filesystem::file_size(dir / "frames" / "frame_000029.png"), 100u);  // a PNG, not the old text
}

// A frames folder another pdw writes: refused naming its pid before the simulation (probe 2).
TEST(RenderCommand, AFramesFolderAnotherProcessWritesIsRefusedNamingItsPid) {
  const pdw_test::TestFolder dir("pdw-commands-render-locked");
  const pdw_test::LockedFolder held(dir / "frames");
  RenderRequest r = clip(dir / "gait.mp4");
  r.job.frames_dir = (dir / "frames").string();
  std::ostringstream simulated;
  try {
    render_walker(r, {nullptr, nullptr, &simulated});
    ADD_FAILURE() << "no error";
  } catch (const pdw::io::FolderInUse& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by pid " + std::to_string(held.pid())), std::string::npos) << e.what();
  }
  EXPECT_EQ(simulated.str(), "");
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000000.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "gait.mp4"));
}

// What would take unbounded memory is refused before the walker file is read (issue 26, probe 6),
// and a job by steps that the longest video does not hold fails before anything is drawn
// (probe 7: --steps 5000 stopped at 600 time units after 129 steps, exit 0).
TEST(RenderCommand, JobsBeyondTheirBoundsAreRefusedBeforeTheWorkTheyWouldTake) {
  const pdw_test::TestFolder dir("pdw-commands-render-bounds");
  RenderRequest r = clip(dir / "gait.mp4");
  r.walker.file = "/nonexistent/walker.json";
  r.job.filmstrip = (dir / "f.png").string();
  for (int tiles : {-1, 1, 65, 100000}) {
    r.job.tiles = tiles;
    EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "tiles = " + std::to_string(tiles) + ": expected a whole number of filmstrip tiles in [2, 64]"));
  }
  r.job.tiles = 8;
  r.job.seconds = 600.5;
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "seconds = 600.5: expected at most 600 time units"));
  r.job.seconds = 0.5;
  r.size = "8192x8192";
  r.job.render.msaa_samples = 4;
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "but it needs about 6.09 GB"));
  r.job.render.msaa_samples = 0;
  r.size = "4096x4096";  // 1.2 GB: within the limit, so the walker file is what fails
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "/nonexistent/walker.json"));

  RenderRequest steps = clip(dir / "cg.mp4");
  steps.walker.file = pdw_test::walkers + "compass-gait.json";
  steps.job.steps = 100000;
  EXPECT_TRUE(pdw_test::FailsWith([&] { render_walker(steps); }, pdw::commands::Failure::Kind::unsuccessful,
                                  "steps = 100000: the walker took "));
  EXPECT_FALSE(std::filesystem::exists(dir / "cg.mp4"));
}

TEST(RenderCommand, SizeCameraAndSettingsAreCheckedBeforeTheWalkerIsRead) {
  RenderRequest r = clip("/nonexistent-folder/gait.mp4");
  r.walker.file = "/nonexistent/walker.json";
  r.size = "10x";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "size 10x: expected WIDTHxHEIGHT, e.g. 1280x720"));
  r.size = "160x120";
  r.camera = "side";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "camera side: expected follow or fixed"));
  r.camera = "fixed";
  r.size = "0x0";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "render setting width = 0"));
  r.size = "160x120";
  EXPECT_TRUE(pdw_test::IsBadRequestAbout([&] { render_walker(r); }, "mp4", "/nonexistent-folder"));  // the output, before the walker
  const pdw_test::TestFolder dir("pdw-commands-render-bad");
  r.job.mp4 = (dir / "gait.mp4").string();
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "/nonexistent/walker.json"));  // then the walker file
}

TEST(RenderCommand, AMechanismFileIsDrawnByTheExactModelOneFramePerFrameTime) {
  const pdw_test::TestFolder dir("pdw-commands-render-mechanism");
  RenderRequest r = clip(dir / "cg.mp4");
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  r.job.seconds = 0.5;
  r.job.frames_dir = (dir / "frames").string();
  render_walker(r);
  const auto probe = pdw::render::testing::probe_mp4(dir / "cg.mp4");
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.decoded_frames, 15);  // 30 fps × 0.5
  EXPECT_EQ(probe.metadata.at("pdw_model"), "mechanism");
  EXPECT_EQ(probe.metadata.at("pdw_slope"), "0.0525");
  EXPECT_EQ(probe.metadata.at("pdw_mechanism.hip_mass"), "10");
  EXPECT_EQ(probe.metadata.at("pdw_outcome"), "walking");
  EXPECT_NE(probe.metadata.at("pdw_walker").find("\"knees\":\"locked\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000014.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000015.png"));
}

// The compass gait's video walk: a job of `seconds` at 30 fps drawn by the exact model.
pdw::render::VideoJob compass_gait_job(double seconds) {
  const std::string file = pdw_test::walkers + "compass-gait.json";
  pdw::render::VideoJob job;
  job.model = pdw::commands::walker_video_model({file, false}, "", {});
  job.seconds = seconds;
  return job;
}

TEST(RenderCommand, AMechanismsFramesFallOnMultiplesOfTheFrameTimeWithItsMassesAndTheStepsSoFar) {
  const auto clips = pdw::render::simulate_video(compass_gait_job(2.0));
  ASSERT_EQ(clips.clip.frames.size(), 60u);
  int heel_strikes = 0;
  for (const auto& e : clips.clip.events) heel_strikes += e.kind == pdw::GaitEventKind::heel_strike;
  ASSERT_GE(heel_strikes, 2);  // the compass gait steps in ~0.75 time units
  std::size_t event = 0;
  int steps = 0;
  for (std::size_t k = 0; k < clips.clip.frames.size(); ++k) {
    const auto& f = clips.clip.frames[k];
    // The compass gait's three point masses (the hip's 10, each leg's 5) as spheres sized by mass.
    std::vector<double> radii;
    for (const auto& s : f.shapes)
      if (s.part == pdw::BodyPart::point_mass) radii.push_back(s.size.x());
    ASSERT_EQ(radii.size(), 3u) << "frame " << k;
    EXPECT_NEAR(radii[0] / radii.back(), std::cbrt(0.5), 1e-12);  // a leg's mass, then the hip's
    EXPECT_NEAR(f.time, double(k) / 30.0, 1e-12);
    for (; event < clips.clip.events.size() && clips.clip.events[event].time <= f.time; ++event)
      steps += clips.clip.events[event].kind == pdw::GaitEventKind::heel_strike;
    EXPECT_EQ(f.steps, steps) << "frame " << k;
  }
}

TEST(RenderCommand, AMechanismsFilmstripEndsOnTheExactModelsHeelStrikesWithAFootDown) {
  // Half a second holds no step: the filmstrip comes from the walk continued to its third heel strike.
  pdw::render::VideoJob job = compass_gait_job(0.5);
  auto clips = pdw::render::simulate_video(job);
  pdw::render::prepare_filmstrip(job, clips);
  ASSERT_FALSE(clips.strip_clip.frames.empty());
  const auto& strip = clips.filmstrip_clip();
  const auto tiles = pdw::render::choose_filmstrip_tiles(strip, 6);
  // The step shown: the last two heel strikes the frames reach.
  std::vector<double> heel;
  for (const auto& e : strip.events)
    if (e.kind == pdw::GaitEventKind::heel_strike && e.time <= strip.frames.back().time) heel.push_back(e.time);
  ASSERT_GE(heel.size(), 2u);
  ASSERT_TRUE(tiles.front().heel_strike && tiles.back().heel_strike);
  EXPECT_LE(std::abs(tiles.front().time - heel[heel.size() - 2]), 0.5 / 30 + 1e-12);
  EXPECT_LE(std::abs(tiles.back().time - heel.back()), 0.5 / 30 + 1e-12);
  for (const auto& tile : {tiles.front(), tiles.back()}) {
    // Both point feet within what half a frame of motion lifts them (the legs swing ~2 rad/s).
    int feet_down = 0;
    for (const auto& s : strip.frames[tile.frame].shapes)
      feet_down += s.part == pdw::BodyPart::foot && std::abs(s.position.z()) < 0.05;
    EXPECT_EQ(feet_down, 2) << "t = " << tile.time;
  }
}

// A model's video walk of `seconds` at 30 fps, the walker file opened by the registry.
pdw::render::VideoClips video_of(const std::string& walker, double seconds, const std::string& model = "") {
  pdw::render::VideoJob job;
  job.model = pdw::commands::walker_video_model({pdw_test::walkers + walker, false}, model, {});
  job.seconds = seconds;
  auto clips = pdw::render::simulate_video(job);
  pdw::render::prepare_filmstrip(job, clips);
  return clips;
}

TEST(RenderCommand, TheKneedWalkersFilmstripMarksItsSwingKneesFirstStrike) {
  if (!std::filesystem::exists(pdw_test::walkers + "hsu-chen-kneed.json"))
    GTEST_SKIP() << "assets/walkers/hsu-chen-kneed.json is not shipped in this tree yet";
  const auto clips = video_of("hsu-chen-kneed.json", 2.0);
  const auto tiles = pdw::render::choose_filmstrip_tiles(clips.filmstrip_clip(), 8);
  ASSERT_TRUE(tiles.front().heel_strike && tiles.back().heel_strike);
  const auto& events = clips.filmstrip_clip().events;
  // The step's swing leg is the one whose heel strike ends it; its first knee strike in the step.
  int swing = -1;
  double knee = -1;
  for (const auto& e : events)
    if (e.kind == pdw::GaitEventKind::heel_strike && std::abs(e.time - tiles.back().time) <= 0.5 / 30) swing = e.leg;
  for (const auto& e : events)
    if (e.kind == pdw::GaitEventKind::knee_strike && e.leg == swing && e.time > tiles.front().time && knee < 0) knee = e.time;
  ASSERT_GE(swing, 0);
  ASSERT_GT(knee, 0) << "the kneed walker's swing knee strikes in every step";
  int marked = 0;
  for (const auto& t : tiles)
    if (t.knee_strike) {
      ++marked;
      EXPECT_LE(std::abs(t.time - knee), 0.5 / 30 + 1e-12);
    }
  EXPECT_EQ(marked, 1);
}

TEST(RenderCommand, TheRimlessWheelIsDrawnFromItsTrajectoryItsStripOnSpokeStrikes) {
  const auto clips = video_of("rimless-wheel.json", 1.0);
  ASSERT_EQ(clips.clip.frames.size(), 30u);
  EXPECT_EQ(clips.walk.outcome, "walking");
  EXPECT_EQ(clips.clip.frames.front().shapes.size(), 9u);  // 8 spokes and the hub
  const auto tags = clips.walk.tags("test");
  EXPECT_NE(std::find(tags.begin(), tags.end(), std::pair<std::string, std::string>{"pdw_model", "rimless_wheel"}), tags.end());
  EXPECT_NE(std::find(tags.begin(), tags.end(), std::pair<std::string, std::string>{"pdw_spokes", "8"}), tags.end());
  const auto tiles = pdw::render::choose_filmstrip_tiles(clips.filmstrip_clip(), 6);
  EXPECT_TRUE(tiles.front().heel_strike && tiles.back().heel_strike);
}

TEST(RenderCommand, ModelPicksAGeneWalkersExactModelAndNothingElse) {
  // --model kneed draws the gene walker by the exact model, and its video says so.
  auto tag = [](const pdw::render::VideoClips& c, const std::string& key) {
    for (const auto& [k, v] : c.walk.tags("test"))
      if (k == key) return v;
    return std::string("(none)");
  };
  const auto kneed = video_of("slope0.05-push.json", 0.2, "kneed");
  EXPECT_EQ(tag(kneed, "pdw_model"), "mechanism");
  EXPECT_EQ(tag(kneed, "pdw_gene_theta"), "(none)");
  const auto ode = video_of("slope0.05-push.json", 0.2);
  EXPECT_EQ(tag(ode, "pdw_model"), "(none)");  // the gene walker's tags as they always were
  EXPECT_NE(tag(ode, "pdw_gene_theta"), "(none)");
  // A mechanism file has one model.
  RenderRequest r = clip("/tmp/unused.mp4");
  r.walker.file = pdw_test::walkers + "compass-gait.json";
  r.model = "ode";
  EXPECT_TRUE(IsBadRequest([&] { render_walker(r); }, "which has one model"));
}

}  // namespace
#endif  // PDW_HAS_RENDER
