#pragma once
// How the exact model's walker looks: its pose at a walk sample (kneed/walk.hpp) as renderer
// shapes (core/scene.hpp), so `pdw render` draws a mechanism file (compass gait, kneed and
// round-foot walkers) from the exact model's own trajectory.
//
// Each leg is a thigh rod (hip → knee) and a shank rod (knee → foot centre), both of thickness
// planar::rod_thickness_per_length × leg length; a round foot is a sphere of its radius at the
// foot centre (touching the ground in stance), a point foot a dot.  Every point mass is a sphere of
// constant density (planar::point_mass_radius, a sphere of the whole walker's mass being
// planar::point_mass_radius_per_length leg lengths in radius): the hip mass (no leg's colour),
// each segment's mass at its centre of mass.  Leg 0 is drawn a rod's thickness behind the plane,
// leg 1 as far in front, so the near leg covers the far one where they cross.

#include <vector>

#include "core/scene.hpp"
#include "kneed/mechanism.hpp"
#include "kneed/walk.hpp"

namespace pdw::kneed {

// The walker at one sample (physical legs 0, 1), with `steps` heel strikes counted so far.
SceneSnapshot scene_snapshot(const Mechanism& mechanism, const WalkSample& sample, int steps);

// One snapshot per sample of the walk, each with the heel strikes of `walk.events` up to its time.
std::vector<SceneSnapshot> scene_snapshots(const Mechanism& mechanism, const WalkTrajectory& walk);

}  // namespace pdw::kneed
