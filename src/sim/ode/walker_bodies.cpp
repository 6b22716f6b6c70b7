#include "sim/ode/walker_bodies.hpp"

#include <algorithm>
#include <cmath>

#include "model/leg_pose.hpp"
#include "sim/ode/canonical_quaternion.hpp"
#include "sim/ode/walker_mass.hpp"

namespace pdw::ode {
namespace {

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d matrix(const dReal* R) {  // ODE: 3x4 row-major
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R[r * 4 + c];
  return m;
}

void set_pose(dBodyID body, const Eigen::Vector3d& p, const Eigen::Matrix3d& rotation) {
  dMatrix3 R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[r * 4 + c] = rotation(r, c);
    R[r * 4 + 3] = 0;
  }
  dBodySetPosition(body, p.x(), p.y(), p.z());
  dBodySetRotation(body, R);
}

// Angle of a body about +x from the slope normal: its z axis is R_x(a)·e_z = (0, −sin a, cos a).
double angle_about_x(dBodyID body) {
  const dReal* R = dBodyGetRotation(body);
  return std::atan2(-R[6], R[10]);
}

void set_body_mass(dBodyID body, const MassProperties& p) {
  dMass m;
  dMassSetZero(&m);
  m.mass = p.mass;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.I[r * 4 + c] = p.inertia(r, c);
  dBodySetMass(body, &m);
}

// Makes one step's ground contact joints in `group`.
struct ContactMaker {
  dWorldID world;
  dJointGroupID group;
  double coulomb_friction;  // 0: unbounded

  // No bounce: plastic impacts (section 2).  Friction unbounded (no slip, section 2), or Coulomb's:
  // the friction pyramid bounds each tangential row by mu times the normal row's force.
  void attach(dContact& contact, dBodyID body, bool frictionless = false) const {
    if (frictionless) {
      contact.surface.mu = 0.0;  // ODE makes no tangential rows for mu = 0
    } else if (coulomb_friction > 0.0) {
      contact.surface.mode |= dContactApprox1;
      contact.surface.mu = coulomb_friction;
    } else {
      contact.surface.mu = dInfinity;
    }
    const dJointID j = dJointCreateContact(world, group, &contact);
    dJointAttach(j, body, nullptr);
  }

  // The contact at the sphere's lowest point p.  Its depth is left to the normal row's target
  // velocity `motion` (ODE's own push-out only pushes, and only beyond the surface layer).
  void foot_contact(const Eigen::Vector3d& p, dGeomID foot, dGeomID ground, dBodyID shank, double motion,
                    bool frictionless) const {
    dContact contact{};
    for (int k = 0; k < 3; ++k) contact.geom.pos[k] = p[k];
    contact.geom.normal[2] = 1.0;
    contact.geom.depth = 0.0;
    contact.geom.g1 = foot;
    contact.geom.g2 = ground;
    contact.surface.mode = dContactMotionN;
    contact.surface.motionN = motion;
    attach(contact, shank, frictionless);
  }

  // The lowest point p pinned where it is, its height pulled to the ground by the joint's ERP
  // (world ERP scaled to the step: the same speed as a resting contact's).
  void pinned_foot(const Eigen::Vector3d& p, dBodyID shank) const {
    const dJointID j = dJointCreateBall(world, group);
    dJointAttach(j, shank, nullptr);
    dJointSetBallAnchor(j, p.x(), p.y(), p.z());
    dJointSetBallAnchor2(j, p.x(), p.y(), 0.0);
  }

  // ODE's own contacts of a geom touching the ground; returns how many.
  int collisions(dGeomID geom, dGeomID ground) const {
    dContact contact[4];
    const int n = dCollide(geom, ground, 4, &contact[0].geom, sizeof(dContact));
    for (int k = 0; k < n; ++k) {
      contact[k].surface.mode = 0;
      attach(contact[k], dGeomGetBody(geom));
    }
    return n;
  }
};

}  // namespace

WalkerBodies::WalkerBodies(World& world, const Walker& walker, const ContactSettings& contact)
    : walker_(walker), coulomb_friction_(contact.coulomb_friction) {
  const Genes& g = walker.genes;
  const dWorldID w = world.id();
  gravity_ = {0.0, walker.gravity * std::sin(walker.slope), -walker.gravity * std::cos(walker.slope)};
  dWorldSetGravity(w, gravity_.x(), gravity_.y(), gravity_.z());
  dWorldSetERP(w, contact.erp);
  dWorldSetCFM(w, contact.cfm);
  dWorldSetContactSurfaceLayer(w, contact.surface_layer);
  ground_ = Geom(dCreatePlane(nullptr, 0, 0, 1, 0));

  const MassProperties thigh = thigh_mass(g);
  const MassProperties shank = shank_mass(g);
  shank_centre_offset_ = shank.centre;
  total_mass_ = 2 * (thigh.mass + shank.mass);
  leg_length_ = pdw::leg_length(g);

  // Joints take their zero angle and anchors from the poses at creation: build straight legs.
  const double hip_height = leg_length_ + g.sphere_radius;
  const Eigen::Vector3d hip(0, 0, hip_height);
  const LegPose straight = leg_pose(g, hip, 0.0, 0.0);
  for (auto& leg : legs_) {
    leg.thigh = dBodyCreate(w);
    set_body_mass(leg.thigh, thigh);
    set_pose(leg.thigh, straight.thigh.position, straight.thigh.rotation);
    leg.thigh_box = Geom(dCreateBox(nullptr, g.thigh_depth, g.thigh_width, g.thigh_length));
    dGeomSetBody(leg.thigh_box.id(), leg.thigh);

    leg.shank = dBodyCreate(w);
    set_body_mass(leg.shank, shank);
    set_pose(leg.shank, straight.shank.position + shank.centre, straight.shank.rotation);
    leg.shank_box = Geom(dCreateBox(nullptr, g.shank_depth, g.shank_width, g.shank_length));
    dGeomSetBody(leg.shank_box.id(), leg.shank);
    dGeomSetOffsetPosition(leg.shank_box.id(), -shank.centre.x(), -shank.centre.y(), -shank.centre.z());
    leg.foot = Geom(dCreateSphere(nullptr, g.sphere_radius));
    dGeomSetBody(leg.foot.id(), leg.shank);
    const Eigen::Vector3d foot = foot_offset_in_shank(g) - shank.centre;
    dGeomSetOffsetPosition(leg.foot.id(), foot.x(), foot.y(), foot.z());

    // Thigh = body 1, shank = body 2, axis +x: flexion (shank swinging back) is a positive angle.
    leg.knee = dJointCreateHinge(w, nullptr);
    dJointAttach(leg.knee, leg.thigh, leg.shank);
    dJointSetHingeAnchor(leg.knee, straight.knee.x(), straight.knee.y(), straight.knee.z());
    dJointSetHingeAxis(leg.knee, 1, 0, 0);
    dJointSetHingeParam(leg.knee, dParamLoStop, 0.0);
    dJointSetHingeParam(leg.knee, dParamHiStop, dInfinity);
    dJointSetHingeParam(leg.knee, dParamBounce, 0.0);
    dJointSetHingeParam(leg.knee, dParamStopERP, contact.knee_stop_erp);
    dJointSetHingeParam(leg.knee, dParamStopCFM, contact.knee_stop_cfm);
  }
  const dBodyID bodies[4] = {legs_[0].thigh, legs_[0].shank, legs_[1].thigh, legs_[1].shank};
  for (int i = 0; i < 4; ++i)
    arrays_[i] = {dBodyGetPosition(bodies[i]), dBodyGetQuaternion(bodies[i]), dBodyGetLinearVel(bodies[i]),
                  dBodyGetAngularVel(bodies[i])};
  hip_ = dJointCreateHinge(w, nullptr);
  dJointAttach(hip_, legs_[0].thigh, legs_[1].thigh);
  dJointSetHingeAnchor(hip_, hip.x(), hip.y(), hip.z());
  dJointSetHingeAxis(hip_, 1, 0, 0);
}

void WalkerBodies::set_initial_pose(double back, double front, double hip_height, double push) {
  const Genes& g = walker_.genes;
  const Eigen::Vector3d hip(0, 0, hip_height);
  const std::array<double, 2> angles{back, front};
  // A rigid rotation about the front foot's contact point, forward = negative about +x.
  const LegPose front_pose = leg_pose(g, hip, front, 0.0);
  const Eigen::Vector3d pivot = front_pose.foot - Eigen::Vector3d(0, 0, g.sphere_radius);
  const Eigen::Vector3d omega(-push, 0, 0);
  for (int i = 0; i < 2; ++i) {
    const LegPose p = leg_pose(g, hip, angles[i], 0.0);
    const Eigen::Vector3d shank_origin = p.shank.position + p.shank.rotation * shank_centre_offset_;
    set_pose(legs_[i].thigh, p.thigh.position, p.thigh.rotation);
    set_pose(legs_[i].shank, shank_origin, p.shank.rotation);
    for (auto [body, origin] : {std::pair{legs_[i].thigh, p.thigh.position}, std::pair{legs_[i].shank, shank_origin}}) {
      const Eigen::Vector3d v = omega.cross(origin - pivot);
      dBodySetLinearVel(body, v.x(), v.y(), v.z());
      dBodySetAngularVel(body, omega.x(), omega.y(), omega.z());
    }
  }
}

void WalkerBodies::set_planar_state(int stance, double contact_y, const std::array<double, 8>& c) {
  // c = stance thigh angle, stance knee flexion, swing thigh angle, swing knee flexion, then rates.
  const Genes& g = walker_.genes;
  const Eigen::Vector3d up(0, 0, 1);
  const double stance_shank = c[0] - c[1];
  const Eigen::Vector3d w_st_thigh(c[4], 0, 0), w_st_shank(c[4] - c[5], 0, 0);
  const Eigen::Vector3d w_sw_thigh(c[6], 0, 0), w_sw_shank(c[6] - c[7], 0, 0);
  // Stance leg, from the ground up.
  const Eigen::Vector3d foot(0, contact_y, g.sphere_radius);
  const Eigen::Vector3d foot_v = w_st_shank.cross(foot - Eigen::Vector3d(0, contact_y, 0));  // rolling
  const Eigen::Matrix3d Rs = rotation_about_x(stance_shank), Rt = rotation_about_x(c[0]);
  const Eigen::Vector3d shank_box = foot - Rs * foot_offset_in_shank(g);
  const Eigen::Vector3d knee = shank_box + Rs * up * (0.5 * g.shank_length);
  const Eigen::Vector3d hip = knee + Rt * up * g.thigh_length;
  auto place = [](dBodyID body, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Eigen::Vector3d& v,
                  const Eigen::Vector3d& w) {
    set_pose(body, p, R);
    dBodySetLinearVel(body, v.x(), v.y(), v.z());
    dBodySetAngularVel(body, w.x(), w.y(), w.z());
  };
  const Eigen::Vector3d st_shank_origin = shank_box + Rs * shank_centre_offset_;
  place(legs_[stance].shank, st_shank_origin, Rs, foot_v + w_st_shank.cross(st_shank_origin - foot), w_st_shank);
  const Eigen::Vector3d knee_v = foot_v + w_st_shank.cross(knee - foot);
  const Eigen::Vector3d st_thigh = knee + Rt * up * (0.5 * g.thigh_length);
  place(legs_[stance].thigh, st_thigh, Rt, knee_v + w_st_thigh.cross(st_thigh - knee), w_st_thigh);
  const Eigen::Vector3d hip_v = knee_v + w_st_thigh.cross(hip - knee);
  // Swing leg, from the hip down.
  const LegPose sw = leg_pose(g, hip, c[2], c[3]);
  place(legs_[1 - stance].thigh, sw.thigh.position, sw.thigh.rotation, hip_v + w_sw_thigh.cross(sw.thigh.position - hip),
        w_sw_thigh);
  const Eigen::Vector3d sw_knee_v = hip_v + w_sw_thigh.cross(sw.knee - hip);
  const Eigen::Vector3d sw_shank_origin = sw.shank.position + sw.shank.rotation * shank_centre_offset_;
  place(legs_[1 - stance].shank, sw_shank_origin, sw.shank.rotation, sw_knee_v + w_sw_shank.cross(sw_shank_origin - sw.knee),
        w_sw_shank);
}

WalkerBodyStates WalkerBodies::state() const {
  WalkerBodyStates s{};
  for (int i = 0; i < 4; ++i) {
    const BodyArrays& b = arrays_[i];
    for (int k = 0; k < 3; ++k) {
      s[i].position[k] = b.position[k];
      s[i].linear_velocity[k] = b.linear_velocity[k];
      s[i].angular_velocity[k] = b.angular_velocity[k];
    }
    for (int k = 0; k < 4; ++k) s[i].quaternion[k] = b.quaternion[k];
  }
  return s;
}

void WalkerBodies::set_state(const WalkerBodyStates& s) {
  const dBodyID bodies[4] = {legs_[0].thigh, legs_[0].shank, legs_[1].thigh, legs_[1].shank};
  for (int i = 0; i < 4; ++i) {
    dBodySetPosition(bodies[i], s[i].position[0], s[i].position[1], s[i].position[2]);
    dBodySetQuaternion(bodies[i], s[i].quaternion);
    dBodySetLinearVel(bodies[i], s[i].linear_velocity[0], s[i].linear_velocity[1], s[i].linear_velocity[2]);
    dBodySetAngularVel(bodies[i], s[i].angular_velocity[0], s[i].angular_velocity[1], s[i].angular_velocity[2]);
  }
}

WalkerBodies::Moved WalkerBodies::canonicalise_quaternions() {
  Moved moved{};
  for (int i = 0; i < 2; ++i) {
    const dBodyID bodies[2] = {legs_[i].thigh, legs_[i].shank};
    for (int b = 0; b < 2; ++b) {
      dQuaternion q;
      if (!make_fixed_point_of_normalise(arrays_[2 * i + b].quaternion, q)) continue;
      dBodySetQuaternion(bodies[b], q);
      (b == 0 ? moved.thigh : moved.shank)[i] = true;
    }
  }
  return moved;
}

int WalkerBodies::add_ground_contacts(dJointGroupID group, const std::array<FootGround, 2>& feet, double depth_rate) {
  const ContactMaker make{dBodyGetWorld(legs_[0].thigh), group, coulomb_friction_};
  int box_contacts = 0;
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    const double depth = foot_depth(i);
    if (feet[i] == FootGround::resting || feet[i] == FootGround::frictionless ||
        (feet[i] == FootGround::may_land && depth >= 0.0)) {
      make.foot_contact(foot_lowest_point(i), leg.foot.id(), ground_.id(), leg.shank, depth_rate * depth,
                        feet[i] == FootGround::frictionless);
    } else if (feet[i] == FootGround::held) {
      make.pinned_foot(foot_lowest_point(i), leg.shank);
    }
    if (feet[i] == FootGround::collide) make.collisions(leg.foot.id(), ground_.id());
    box_contacts += make.collisions(leg.shank_box.id(), ground_.id());
    box_contacts += make.collisions(leg.thigh_box.id(), ground_.id());
  }
  return box_contacts;
}

double WalkerBodies::foot_depth(int leg) const {
  return walker_.genes.sphere_radius - dGeomGetPosition(legs_[leg].foot.id())[2];
}

double WalkerBodies::foot_normal_velocity(int leg) const {
  // The lowest point moves as the sphere's centre along the normal (ω × (−R e_z) has no z part).
  const dReal* c = dGeomGetPosition(legs_[leg].foot.id());
  dVector3 v;
  dBodyGetPointVel(legs_[leg].shank, c[0], c[1], c[2], v);
  return v[2];
}

Eigen::Vector3d WalkerBodies::foot_lowest_point(int leg) const {
  return vec(dGeomGetPosition(legs_[leg].foot.id())) - Eigen::Vector3d(0, 0, walker_.genes.sphere_radius);
}

// ODE's own hinge angle, which its stop acts on: locating a knee strike on any other measure of
// flexion would leave the stop engaging a little before or after the located instant.
double WalkerBodies::knee_flexion(int leg) const { return dJointGetHingeAngle(legs_[leg].knee); }
// ODE's hinge angle is 2·atan2(|v|, ±w) of the relative rotation (w, v) = conj(q_thigh)·q_shank
// (times the conjugate of the rotation at creation, the identity: the legs are built straight),
// wrapped to (−π, π]: its size is at most 2·|v| / |w|.  Asking for 4·|v| / |w| < band leaves a
// factor 2 against rounding here and in ODE (~1e-16 against bands of ~1e-6).
bool WalkerBodies::knee_surely_within(int leg, double band) const {
  dQuaternion r;
  relative_rotation(arrays_[2 * leg].quaternion, arrays_[2 * leg + 1].quaternion, r);
  const double v2 = r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
  return 16.0 * v2 < band * band * r[0] * r[0];
}

void relative_rotation(const dReal* a, const dReal* b, dQuaternion r) {
  r[0] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  r[1] = a[0] * b[1] - b[0] * a[1] - (a[2] * b[3] - a[3] * b[2]);
  r[2] = a[0] * b[2] - b[0] * a[2] - (a[3] * b[1] - a[1] * b[3]);
  r[3] = a[0] * b[3] - b[0] * a[3] - (a[1] * b[2] - a[2] * b[1]);
}

double WalkerBodies::knee_flexion_rate(int leg) const { return dJointGetHingeAngleRate(legs_[leg].knee); }
double WalkerBodies::knee_flexion_geometric(int leg) const { return thigh_angle(leg) - shank_angle(leg); }
double WalkerBodies::thigh_angle(int leg) const { return angle_about_x(legs_[leg].thigh); }
double WalkerBodies::shank_angle(int leg) const { return angle_about_x(legs_[leg].shank); }
double WalkerBodies::thigh_rate(int leg) const { return dBodyGetAngularVel(legs_[leg].thigh)[0]; }
double WalkerBodies::shank_rate(int leg) const { return dBodyGetAngularVel(legs_[leg].shank)[0]; }

Eigen::Vector3d WalkerBodies::hip() const {
  dVector3 a;
  dJointGetHingeAnchor(hip_, a);
  return vec(a);
}

Eigen::Vector3d WalkerBodies::hip_velocity() const {
  const Eigen::Vector3d h = hip();
  dVector3 v;
  dBodyGetPointVel(legs_[0].thigh, h.x(), h.y(), h.z(), v);
  return vec(v);
}

double WalkerBodies::hip_separation() const {
  dVector3 a, b;
  dJointGetHingeAnchor(hip_, a);
  dJointGetHingeAnchor2(hip_, b);
  return (vec(a) - vec(b)).norm();
}

double WalkerBodies::knee_separation(int leg) const {
  dVector3 a, b;
  dJointGetHingeAnchor(legs_[leg].knee, a);
  dJointGetHingeAnchor2(legs_[leg].knee, b);
  return (vec(a) - vec(b)).norm();
}

bool WalkerBodies::finite() const {
  for (const auto& b : state()) {
    for (double x : b.position) if (!std::isfinite(x)) return false;
    for (double x : b.quaternion) if (!std::isfinite(x)) return false;
    for (double x : b.linear_velocity) if (!std::isfinite(x)) return false;
    for (double x : b.angular_velocity) if (!std::isfinite(x)) return false;
  }
  return true;
}

void WalkerBodies::set_knee_stop(int leg, KneeStop mode, double rest_band) {
  // lo == hi makes ODE's row two-sided and always present; with stop ERP 0 it holds the angle.
  const double lo = mode == KneeStop::resting ? rest_band : mode == KneeStop::none ? -dInfinity : 0.0;
  const double hi = mode == KneeStop::held ? 0.0 : dInfinity;
  dJointSetHingeParam(legs_[leg].knee, dParamLoStop, lo);
  dJointSetHingeParam(legs_[leg].knee, dParamHiStop, hi);
}

double WalkerBodies::energy() const {
  double e = 0.0;
  for (const auto& leg : legs_) {
    for (dBodyID body : {leg.thigh, leg.shank}) {
      dMass m;
      dBodyGetMass(body, &m);
      const Eigen::Vector3d v = vec(dBodyGetLinearVel(body));
      const Eigen::Vector3d w = vec(dBodyGetAngularVel(body));
      const Eigen::Matrix3d R = matrix(dBodyGetRotation(body));
      Eigen::Matrix3d I;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) I(r, c) = m.I[r * 4 + c];
      const Eigen::Vector3d p = vec(dBodyGetPosition(body));
      e += 0.5 * m.mass * v.squaredNorm() + 0.5 * w.dot(R * I * R.transpose() * w) - m.mass * gravity_.dot(p);
    }
  }
  return e;
}

SceneSnapshot WalkerBodies::snapshot() const {
  SceneSnapshot s;
  s.hip = hip();
  const Genes& g = walker_.genes;
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    auto shape = [&](const Geom& geom, ShapeKind kind, BodyPart part, Eigen::Vector3d size) {
      ShapeSnapshot sh;
      sh.kind = kind;
      sh.part = part;
      sh.leg = i;
      sh.size = size;
      sh.position = vec(dGeomGetPosition(geom.id()));
      sh.rotation = matrix(dGeomGetRotation(geom.id()));
      s.shapes.push_back(sh);
    };
    shape(leg.thigh_box, ShapeKind::box, BodyPart::thigh, {g.thigh_depth, g.thigh_width, g.thigh_length});
    shape(leg.shank_box, ShapeKind::box, BodyPart::shank, {g.shank_depth, g.shank_width, g.shank_length});
    shape(leg.foot, ShapeKind::sphere, BodyPart::foot, {g.sphere_radius, g.sphere_radius, g.sphere_radius});
  }
  return s;
}

}  // namespace pdw::ode
