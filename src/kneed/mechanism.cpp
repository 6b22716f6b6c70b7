#include "kneed/mechanism.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/number_text.hpp"

namespace pdw::kneed {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& expected) {
  throw std::invalid_argument("mechanism: " + field + " = " + exact_text(value) + ", expected " + expected);
}

void check_segment(const std::string& name, const Segment& s) {
  if (!(s.length > 0.0 && std::isfinite(s.length))) bad(name + ".length", s.length, "a length > 0");
  if (!(s.mass >= 0.0 && std::isfinite(s.mass))) bad(name + ".mass", s.mass, "a mass >= 0");
  if (!(s.inertia >= 0.0 && std::isfinite(s.inertia))) bad(name + ".inertia", s.inertia, "an inertia >= 0");
  if (!std::isfinite(s.com_along)) bad(name + ".com_along", s.com_along, "a finite distance");
  if (!std::isfinite(s.com_across)) bad(name + ".com_across", s.com_across, "a finite distance");
}

}  // namespace

void validate(const Mechanism& m) {
  check_segment("thigh", m.thigh);
  check_segment("shank", m.shank);
  if (!(m.foot.radius >= 0.0 && std::isfinite(m.foot.radius))) bad("foot.radius", m.foot.radius, "a radius >= 0");
  if (!std::isfinite(m.foot.forward)) bad("foot.forward", m.foot.forward, "a finite distance");
  if (!(m.hip_mass >= 0.0 && std::isfinite(m.hip_mass))) bad("hip_mass", m.hip_mass, "a mass >= 0");
  if (!(m.total_mass() > 0.0)) bad("total mass", m.total_mass(), "> 0");
  if (!(std::abs(m.slope) < std::numbers::pi / 2)) bad("slope", m.slope, "an angle within (-pi/2, pi/2)");
  if (!(m.gravity > 0.0 && std::isfinite(m.gravity))) bad("gravity", m.gravity, "> 0");
  if (m.latch_holds_heel_strike && !m.stance_knee_latch)
    throw std::invalid_argument("mechanism: latch_holds_heel_strike is set without stance_knee_latch, expected it only with a stance latch");
  if (!m.knees_locked) {
    // The swing shank turning about its knee must have inertia, or its acceleration is undefined.
    const double about_knee = m.shank.inertia + m.shank.mass * (m.shank.com_along * m.shank.com_along +
                                                               m.shank.com_across * m.shank.com_across);
    if (!(about_knee > 0.0))
      bad("shank inertia about the knee", about_knee, "> 0 when the knees are free (or set knees locked)");
    const double thigh_about_hip = m.thigh.inertia + m.thigh.mass * (m.thigh.com_along * m.thigh.com_along +
                                                                   m.thigh.com_across * m.thigh.com_across);
    if (!(thigh_about_hip + m.shank.mass * m.thigh.length * m.thigh.length > 0.0))
      bad("leg inertia about the hip", thigh_about_hip, "> 0 when the knees are free");
  }
}

}  // namespace pdw::kneed
