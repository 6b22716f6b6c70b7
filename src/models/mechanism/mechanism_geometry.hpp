#pragma once
// The exact model's walker as shapes to draw (core/scene.hpp), from a sample of its walk: each
// thigh and shank a thin box (a rod) along its axis, each foot a sphere (its radius; a point foot
// a small one), the legs a little apart across the slope so that both show.

#include "core/scene.hpp"
#include "kneed/mechanism.hpp"
#include "kneed/walk.hpp"

namespace pdw::models::mechanism {

SceneSnapshot mechanism_scene(const kneed::Mechanism& m, const kneed::WalkSample& s, int steps);

}  // namespace pdw::models::mechanism
