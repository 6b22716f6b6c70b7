#include "kneed/scene_clip.hpp"

#include "core/planar_shapes.hpp"
#include "kneed/kinematics.hpp"

namespace pdw::kneed {
namespace {

planar::PlanePoint plane(const PointState<double>& p) { return {p.y, p.z}; }

}  // namespace

SceneSnapshot scene_snapshot(const Mechanism& m, const WalkSample& s, int steps) {
  const double leg = m.leg_length();
  const double thickness = planar::rod_thickness_per_length * leg;
  const double total = m.total_mass(), reference_radius = planar::point_mass_radius_per_length * leg;
  // The floating chain from the hip, leg A = physical leg 0, leg B = physical leg 1.
  const auto alpha = segment_angles<double>({s.thigh[0], s.knee[0], s.thigh[1], s.knee[1]});
  const auto chain = Chain<double>::floating(s.hip_y, s.hip_z, alpha, {});
  const auto terms = floating_terms(m);
  auto at = [&](Point p) { return plane(chain.point(terms[static_cast<int>(p)])); };

  SceneSnapshot snap;
  snap.time = s.time;
  snap.steps = steps;
  snap.hip = {0.0, s.hip_y, s.hip_z};
  const planar::PlanePoint hip{s.hip_y, s.hip_z};
  const Point knee[2] = {Point::knee_a, Point::knee_b}, foot[2] = {Point::foot_a, Point::foot_b};
  const Point thigh_com[2] = {Point::thigh_a, Point::thigh_b}, shank_com[2] = {Point::shank_a, Point::shank_b};
  for (int l = 0; l < 2; ++l) {
    const double lateral = l == 0 ? -thickness : thickness;
    const planar::PlanePoint k = at(knee[l]), f = at(foot[l]);
    snap.shapes.push_back(planar::rod(hip, k, thickness, BodyPart::thigh, l, lateral));
    snap.shapes.push_back(planar::rod(k, f, thickness, BodyPart::shank, l, lateral));
    const double foot_radius = m.foot.radius > 0.0 ? m.foot.radius : planar::point_foot_radius_per_length * leg;
    snap.shapes.push_back(planar::ball(f, foot_radius, BodyPart::foot, l, lateral));
    if (m.thigh.mass > 0.0)
      snap.shapes.push_back(planar::point_mass(at(thigh_com[l]), m.thigh.mass, total, reference_radius, l, lateral));
    if (m.shank.mass > 0.0)
      snap.shapes.push_back(planar::point_mass(at(shank_com[l]), m.shank.mass, total, reference_radius, l, lateral));
  }
  if (m.hip_mass > 0.0) snap.shapes.push_back(planar::point_mass(hip, m.hip_mass, total, reference_radius, planar::no_leg));
  return snap;
}

std::vector<SceneSnapshot> scene_snapshots(const Mechanism& m, const WalkTrajectory& walk) {
  std::vector<SceneSnapshot> out;
  out.reserve(walk.samples.size());
  std::size_t next_event = 0;
  int steps = 0;
  for (const WalkSample& s : walk.samples) {
    for (; next_event < walk.events.size() && walk.events[next_event].time <= s.time; ++next_event)
      steps += walk.events[next_event].kind == EventKind::heel_strike;
    out.push_back(scene_snapshot(m, s, steps));
  }
  return out;
}

}  // namespace pdw::kneed
