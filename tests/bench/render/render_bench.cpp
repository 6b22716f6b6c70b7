// Frames per second of the renderer, the encoder and the whole pipeline, beside the usual
// alternative measured in the same run: piping the same RGBA frames into the `ffmpeg` command
// with the same encoder settings (what MuJoCo's and PyBullet's recorders do).
//
//   pdw_bench_render [frames=300] [preset=veryfast] [reps=3] [profile|profile-render]
//
// With `profile`, only the in-process end to end case at 1280x720, once, its CPU time printed (with
// `profile-render` only its rendering): the run to put under `perf record` or callgrind.
//
// Each in-process case and its ffmpeg-CLI counterpart run alternately `reps` times; the table shows
// medians, and the ratios of wall time and of CPU time (this process + the ffmpeg child) to the CLI.
//
// Wall-clock figures on a shared machine move with the load; compare the ratios of one run.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "render/video/clip_frame.hpp"
#include "render/video/frame_renderer.hpp"
#include "render/video/image.hpp"
#include "render/video/render_mp4.hpp"
#include "render/video/video_encoder.hpp"
#include "scene_fixture.hpp"

namespace {

using namespace pdw::render;
namespace fs = std::filesystem;

double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Measure {
  double seconds = 0, cpu = 0;
};

template <class F>
Measure measure(F&& body) {
  const double c0 = cpu_seconds(RUSAGE_SELF) + cpu_seconds(RUSAGE_CHILDREN);
  const auto t0 = std::chrono::steady_clock::now();
  body();
  const auto t1 = std::chrono::steady_clock::now();
  return {std::chrono::duration<double>(t1 - t0).count(),
          cpu_seconds(RUSAGE_SELF) + cpu_seconds(RUSAGE_CHILDREN) - c0};
}

void row(const char* what, int w, int h, int frames, const Measure& m, const Measure* baseline = nullptr) {
  const double fps = frames / m.seconds;
  std::printf("| %-34s | %4dx%-4d | %8.1f | %7.2f | %7.2f |", what, w, h, fps, 1e3 * m.seconds / frames,
              1e3 * m.cpu / frames);
  if (baseline) std::printf(" %5.2fx | %5.2fx |\n", baseline->seconds / m.seconds, baseline->cpu / m.cpu);
  else std::printf("        |        |\n");
}

// Runs a and b alternately `reps` times (so a change in the machine's load hits both) and keeps
// the median wall time and the median CPU time of each.
template <class A, class B>
std::pair<Measure, Measure> paired(int reps, A&& a, B&& b) {
  std::vector<Measure> ma, mb;
  for (int i = 0; i < reps; ++i) {
    ma.push_back(measure(a));
    mb.push_back(measure(b));
  }
  auto median = [](std::vector<Measure> v) {
    std::vector<double> s, c;
    for (const auto& m : v) s.push_back(m.seconds), c.push_back(m.cpu);
    std::sort(s.begin(), s.end());
    std::sort(c.begin(), c.end());
    return Measure{s[s.size() / 2], c[c.size() / 2]};
  };
  return {median(ma), median(mb)};
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

void bench_size(int w, int h, int frames, int reps, const std::string& preset, const fs::path& dir) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.preset = preset;
  const pdw::SceneClip clip = testing::fake_clip(frames, s.fps, 0.2);

  // Render only: the render thread's work (snapshot -> RGBA in a reused buffer, overlay included).
  std::vector<Image> rendered(30, Image(w, h));  // kept for the encode-only rows
  {
    auto r = make_frame_renderer(w, h, s);
    draw_clip_frame(*r, clip, 0, s, rendered[0].rgba.data());  // shader compilation out of the timing
    const Measure m = measure([&] {
      for (int i = 0; i < frames; ++i) draw_clip_frame(*r, clip, std::size_t(i), s, rendered[std::size_t(i) % 30].rgba.data());
    });
    row("render only (per-pixel, 1 thread)", w, h, frames, m);
    RenderSettings ms = s;
    ms.msaa_samples = 4;
    auto r4 = make_frame_renderer(w, h, ms);
    Image scratch(w, h);
    draw_clip_frame(*r4, clip, 0, ms, scratch.rgba.data());
    const int n4 = std::max(30, frames / 4);
    const Measure m4 = measure([&] {
      for (int i = 0; i < n4; ++i) draw_clip_frame(*r4, clip, std::size_t(i), ms, scratch.rgba.data());
    });
    row("render only, 4x MSAA", w, h, n4, m4);
  }
  const std::string ffmpeg_args = " -y -loglevel error -f rawvideo -pix_fmt rgba -s " + std::to_string(w) + "x" +
                                  std::to_string(h) + " -r 30 -i - -c:v libx264 -preset " + preset +
                                  " -crf 23 -pix_fmt yuv420p -movflags +faststart ";
  // Encode only: the same 30 rendered frames over and over.
  {
    const auto [p, m] = paired(
        reps,
        [&] {
          FILE* pipe = popen(("ffmpeg" + ffmpeg_args + (dir / "encode_cli.mp4").string()).c_str(), "w");
          for (int i = 0; i < frames; ++i)
            std::fwrite(rendered[std::size_t(i) % 30].rgba.data(), 1, rendered[0].rgba.size(), pipe);
          pclose(pipe);
        },
        [&] {
          VideoEncoder enc(dir / "encode.mp4", {w, h, 30.0, preset, 23}, {});
          for (int i = 0; i < frames; ++i) enc.add_frame(rendered[std::size_t(i) % 30].rgba.data());
          enc.finish();
        });
    row("encode only, ffmpeg CLI pipe", w, h, frames, p);
    row("encode only, libavcodec in-process", w, h, frames, m, &p);
  }
  // End to end: scene -> MP4.
  {
    const auto [p, m] = paired(
        reps,
        [&] {
          auto r = make_frame_renderer(w, h, s);
          Image frame(w, h);
          FILE* pipe = popen(("ffmpeg" + ffmpeg_args + (dir / "e2e_cli.mp4").string()).c_str(), "w");
          for (int i = 0; i < frames; ++i) {
            draw_clip_frame(*r, clip, std::size_t(i), s, frame.rgba.data());
            std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe);
          }
          pclose(pipe);
        },
        [&] { render_mp4(clip, s, {}, dir / "e2e.mp4"); });
    row("end to end, frames piped to ffmpeg", w, h, frames, p);
    row("end to end, render_mp4 (2 threads)", w, h, frames, m, &p);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  const std::string preset = argc > 2 ? argv[2] : "veryfast";
  const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const fs::path dir = fs::temp_directory_path() / ("pdw_bench_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string profile = argc > 4 ? argv[4] : "";
  if (profile == "profile" || profile == "profile-render") {
    RenderSettings s;
    s.preset = preset;
    const pdw::SceneClip clip = testing::fake_clip(frames, s.fps, 0.2);
    if (profile == "profile") {
      const Measure m = measure([&] { render_mp4(clip, s, {}, dir / "profile.mp4"); });
      row("end to end, render_mp4 (2 threads)", s.width, s.height, frames, m);
    } else {
      auto r = make_frame_renderer(s.width, s.height, s);
      Image frame(s.width, s.height);
      const Measure m = measure([&] {
        for (int i = 0; i < frames; ++i) draw_clip_frame(*r, clip, std::size_t(i), s, frame.rgba.data());
      });
      row("render only (per-pixel, 1 thread)", s.width, s.height, frames, m);
    }
    fs::remove_all(dir);
    return 0;
  }
  std::printf("pdw_bench_render: %d frames x %d alternating repetitions (medians), preset %s, crf 23, synthetic walker, %ld cores, LP_NUM_THREADS=%s\n",
              frames, reps, preset.c_str(), sysconf(_SC_NPROCESSORS_ONLN),
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "unset");
  std::printf("load average at start: %s (the machine is shared: compare ratios within this run)\n\n",
              load_average().c_str());
  std::printf("| %-34s | %-9s | %8s | %7s | %7s | %6s | %6s |\n", "case", "size", "frames/s", "ms/frm", "CPU ms",
              "wall x", "CPU x");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(11, '-').c_str(),
              std::string(10, '-').c_str(), std::string(9, '-').c_str(), std::string(9, '-').c_str(),
              std::string(8, '-').c_str(), std::string(8, '-').c_str());
  for (auto [w, h] : {std::pair{640, 480}, std::pair{1280, 720}}) bench_size(w, h, frames, reps, preset, dir);
  std::printf("\nload average at end: %s\n", load_average().c_str());
  fs::remove_all(dir);
  return 0;
}
