#pragma once
// The colours of a picture (linear 0..1 RGB).  Each leg has its own hue so a viewer (and a pixel
// test) can tell them apart; thigh, shank and foot are shades of it.

#include <array>

#include "core/scene.hpp"

namespace pdw::render {

using Rgb = std::array<float, 3>;

inline constexpr Rgb background_colour{0.86f, 0.90f, 0.96f};
inline constexpr Rgb ground_colour_a{0.56f, 0.66f, 0.44f};  // stripes alternate a, b along the slope
inline constexpr Rgb ground_colour_b{0.45f, 0.55f, 0.35f};
inline constexpr Rgb leg_colours[2] = {{0.93f, 0.47f, 0.13f},   // leg 0: orange
                                       {0.16f, 0.42f, 0.90f}};  // leg 1: blue

inline constexpr Rgb neutral_colour{0.30f, 0.30f, 0.34f};  // shapes of no leg (hip mass, wheel hub)
inline constexpr Rgb spoke_colour{0.55f, 0.55f, 0.60f};    // a rimless wheel's spokes, no leg

// Thigh, shank, foot and a leg's point masses are shades of the leg's hue (the masses darkest, so
// they stand out against their rod); shapes of no leg are greys.
inline Rgb part_colour(int leg, BodyPart part) {
  if (leg < 0) return part == BodyPart::spoke ? spoke_colour : neutral_colour;
  const Rgb base = leg_colours[leg == 0 ? 0 : 1];
  const float k = part == BodyPart::thigh || part == BodyPart::spoke ? 1.0f
                  : part == BodyPart::shank ? 0.85f
                  : part == BodyPart::foot  ? 0.65f
                                            : 0.7f;
  return {base[0] * k, base[1] * k, base[2] * k};
}

}  // namespace pdw::render
