#include "render/video/filmstrip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/video/bitmap_font.hpp"
#include "render/video/camera.hpp"
#include "render/video/frame_renderer.hpp"

namespace pdw::render {
namespace {

std::size_t nearest_frame(const SceneClip& clip, double t) {
  const auto& f = clip.frames;
  auto it = std::lower_bound(f.begin(), f.end(), t, [](const SceneSnapshot& s, double v) { return s.time < v; });
  if (it == f.end()) return f.size() - 1;
  if (it != f.begin() && t - std::prev(it)->time <= it->time - t) --it;
  return std::size_t(it - f.begin());
}

constexpr std::array<std::uint8_t, 3> kHeelColour{200, 30, 30}, kKneeColour{120, 40, 170};

}  // namespace

std::vector<FilmstripTile> choose_filmstrip_tiles(const SceneClip& clip, int tiles) {
  if (tiles < 2) throw std::invalid_argument("filmstrip: tiles = " + std::to_string(tiles) + ", expected >= 2");
  if (clip.frames.empty()) throw std::invalid_argument("filmstrip: the clip has no frames");
  const double t_end = clip.frames.back().time;
  std::vector<double> heel;
  for (const auto& e : clip.events)
    if (e.kind == GaitEventKind::heel_strike && e.time >= clip.frames.front().time && e.time <= t_end)
      heel.push_back(e.time);
  std::sort(heel.begin(), heel.end());
  if (heel.size() < 2)
    throw std::invalid_argument("filmstrip: needs a complete step (two heel strikes) inside the clip, found " +
                                std::to_string(heel.size()) + " heel strike(s)");
  const double t0 = heel[heel.size() - 2], t1 = heel.back();
  // The swing leg of this step is the one whose heel strike ends it; its knee strike is the one the
  // paper's figure 3 shows (the stance knee may report strikes too).
  int swing_leg = -1;
  for (const auto& e : clip.events)
    if (e.kind == GaitEventKind::heel_strike && e.time == t1) swing_leg = e.leg;

  std::vector<FilmstripTile> out(static_cast<std::size_t>(tiles));
  for (int i = 0; i < tiles; ++i) out[std::size_t(i)].time = t0 + (t1 - t0) * i / (tiles - 1);
  out.front().heel_strike = out.back().heel_strike = true;
  // Only the first: a knee that bounces on its stop reports further strikes in the same swing.
  double knee = std::numeric_limits<double>::infinity();
  for (const auto& e : clip.events)
    if (e.kind == GaitEventKind::knee_strike && e.leg == swing_leg && e.time > t0 && e.time < t1)
      knee = std::min(knee, e.time);
  if (std::isfinite(knee) && out.size() > 2) {
    // Move the nearest inner tile onto it (the end tiles stay on the heel strikes).
    std::size_t best = 1;
    for (std::size_t i = 1; i + 1 < out.size(); ++i)
      if (std::abs(out[i].time - knee) < std::abs(out[best].time - knee)) best = i;
    out[best].time = knee;
    out[best].knee_strike = true;
  }
  for (auto& tile : out) {
    tile.frame = nearest_frame(clip, tile.time);
    tile.time = clip.frames[tile.frame].time;
  }
  return out;
}

Image render_filmstrip(const SceneClip& clip, const RenderSettings& settings, const FilmstripSettings& strip) {
  validate(settings);
  if (strip.tile_width < 16 || strip.tile_height < 16 || strip.tile_width % 2 || strip.tile_height % 2 ||
      strip.gap < 0)
    throw std::invalid_argument("filmstrip: tile " + std::to_string(strip.tile_width) + "x" +
                                std::to_string(strip.tile_height) + " gap " + std::to_string(strip.gap) +
                                ", expected even sizes >= 16 and gap >= 0");
  const auto tiles = choose_filmstrip_tiles(clip, strip.tiles);

  RenderSettings tile_settings = settings;
  tile_settings.width = strip.tile_width;
  tile_settings.height = strip.tile_height;
  tile_settings.camera.mode = CameraMode::fixed;
  tile_settings.camera.fixed_y = 0.5 * (clip.frames[tiles.front().frame].hip.y() + clip.frames[tiles.back().frame].hip.y());
  if (tile_settings.camera.distance <= 0) {
    // The strip's tiles are narrow: stand back far enough for a whole step's stride to fit.
    tile_settings.camera.distance = 4.4 * figure_height(clip);
  }
  auto renderer = make_frame_renderer(strip.tile_width, strip.tile_height, tile_settings);

  const int n = int(tiles.size());
  Image out(n * strip.tile_width + (n + 1) * strip.gap, strip.tile_height + 2 * strip.gap);
  std::fill(out.rgba.begin(), out.rgba.end(), std::uint8_t(255));
  Image tile(strip.tile_width, strip.tile_height);
  const int scale = std::max(1, strip.tile_height / 180);
  for (int i = 0; i < n; ++i) {
    const auto& t = tiles[std::size_t(i)];
    renderer->render(clip.frames[t.frame], clip.slope, camera_for_frame(clip, t.frame, tile_settings.camera),
                     tile.rgba.data());
    if (strip.labels) {
      char text[32];
      std::snprintf(text, sizeof text, "T %.2f", t.time);
      draw_text(tile.rgba.data(), tile.width, tile.height, 3 * scale, 3 * scale, text, scale, {30, 30, 40});
      const char* mark = t.heel_strike ? "HEEL STRIKE" : t.knee_strike ? "KNEE STRIKE" : nullptr;
      if (mark) {
        const auto colour = t.heel_strike ? kHeelColour : kKneeColour;
        const int bar = (glyph_height + 4) * scale;
        fill_rect(tile.rgba.data(), tile.width, tile.height, 0, tile.height - bar, tile.width, bar, colour, 255);
        draw_text(tile.rgba.data(), tile.width, tile.height, (tile.width - text_width(mark, scale)) / 2,
                  tile.height - bar + 2 * scale, mark, scale, {255, 255, 255});
      }
    }
    const int x0 = strip.gap + i * (strip.tile_width + strip.gap);
    for (int y = 0; y < tile.height; ++y)
      std::copy(tile.pixel(0, y), tile.pixel(0, y) + 4 * tile.width, out.pixel(x0, strip.gap + y));
  }
  return out;
}

}  // namespace pdw::render
