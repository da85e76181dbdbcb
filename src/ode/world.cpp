#include "pedgait/sim_ode/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "vec3_ops.hpp"

// ODE's random numbers, one stream per thread. QuickStep reorders its constraints with dRandInt,
// whose seed ODE keeps once per process; the worlds keep their own seed (OdeWorld::step sets it
// before a step and reads it back after), but two worlds stepped in two threads would still share
// ODE's one variable, and each would make the other's run depend on the timing. These
// definitions take the place of ODE's (the library calls them through its PLT, and the program's
// definition comes first), with the same generator and the same mapping to 0..n-1, so that a
// world's results are the same bits as with ODE's own, alone or beside others
// (tests/ode/threads_test.cpp).
namespace {
thread_local std::uint32_t t_ode_seed = 0;
}  // namespace

#define PEDGAIT_ODE_EXPORT extern "C" __attribute__((visibility("default")))

PEDGAIT_ODE_EXPORT unsigned long dRand() {
  t_ode_seed = 1664525U * t_ode_seed + 1013904223U;
  return t_ode_seed;
}
PEDGAIT_ODE_EXPORT unsigned long dRandGetSeed() {
  return t_ode_seed;
}
PEDGAIT_ODE_EXPORT void dRandSetSeed(unsigned long s) {
  t_ode_seed = static_cast<std::uint32_t>(s);
}
PEDGAIT_ODE_EXPORT int dRandInt(int n) {
  // ODE 0.16's mapping of a 32-bit draw to 0 .. n - 1 (folding the bits for small n)
  std::uint32_t r = static_cast<std::uint32_t>(dRand());
  const auto un = static_cast<std::uint32_t>(n);
  if (un <= 0x10U) {
    r ^= r >> 16;
    r ^= r >> 8;
    r ^= r >> 4;
    if (un <= 0x2U) {
      r ^= r >> 2;
      r ^= r >> 1;
      return static_cast<int>(r & (un >> 1));
    }
    if (un <= 0x4U) {
      r ^= r >> 2;
      return static_cast<int>(((r & 0x3U) * un) >> 2);
    }
    return static_cast<int>(((r & 0xfU) * un) >> 4);
  }
  if (un <= 0x100U) {
    r ^= r >> 16;
    r ^= r >> 8;
    return static_cast<int>(((r & 0xffU) * un) >> 8);
  }
  if (un <= 0x10000U) {
    r ^= r >> 16;
    return static_cast<int>(((r & 0xffffU) * un) >> 16);
  }
  return static_cast<int>((static_cast<std::uint64_t>(r) * un) >> 32);
}

#undef PEDGAIT_ODE_EXPORT

namespace pedgait::ode {

namespace {

constexpr int kContactsPerGeom = 4;
// a geom whose lowest point is this far above the highest ground is not tested for contact [m]
constexpr double kClearance = 1e-3;

void init_ode_once() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  dAllocateODEDataForThread(dAllocateMaskAll);
}

Vec3 to_vec3(const dReal* p) {
  return {p[0], p[1], p[2]};
}

// mass of a solid rod of radius r from a to b, in world axes (bodies start unrotated)
dMass rod_mass(double m, Vec3 a, Vec3 b, double r) {
  const Vec3 d = b - a;
  const double len = norm3(d);
  const Vec3 u = len > 0 ? d * (1 / len) : Vec3{0, 0, 1};
  const double across = m * (len * len / 12 + r * r / 4);
  const double along = m * r * r / 2;
  // I = across (E - u u^T) + along u u^T
  const auto element = [&](double ui, double uj, bool diagonal) {
    return across * ((diagonal ? 1.0 : 0.0) - ui * uj) + along * ui * uj;
  };
  dMass mass;
  dMassSetParameters(&mass, m, 0, 0, 0, element(u.x, u.x, true), element(u.y, u.y, true),
                     element(u.z, u.z, true), element(u.x, u.y, false), element(u.x, u.z, false),
                     element(u.y, u.z, false));
  return mass;
}

}  // namespace

struct OdeWorld::Impl {
  Robot robot;
  ModelSpec spec;
  TerrainShape shape;
  WorldOptions options;
  dWorldID world = nullptr;
  // each world steps on a threading implementation of its own: ODE's default one is shared by
  // every world of the process, and two worlds stepped in two threads corrupt its job list
  dThreadingImplementationID threading = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID plane = nullptr;
  dGeomID field = nullptr;
  dHeightfieldDataID field_data = nullptr;
  std::vector<double> heights;  // the height field's samples (referenced by ODE)
  // sensors, numbered: the feet 0 .. legs - 1, then the wheels, then the chassis
  int legs = 0;
  int wheel_count = 0;
  int chassis_sensor = 0;
  int sensors = 0;
  int max_contacts = 0;
  dBodyID chassis = nullptr;
  std::vector<dBodyID> wheels;
  std::vector<std::array<dBodyID, 3>> links;
  std::vector<std::array<dJointID, 3>> joints;
  std::vector<dJointID> axles;
  std::vector<dGeomID> geoms;  // feet, wheels, chassis: the only colliding geoms
  Vec3 origin_local;           // chassis point above the body frame's origin, chassis frame [m]
  // contact feedback, sized once (ODE keeps pointers into it); owner[k] is the sensor of contact k
  std::vector<dJointFeedback> feedback;
  std::vector<int> owner;
  std::vector<double> force;
  std::vector<Vec3> force_sum;  // per sensor, within a step
  // ground normal of each foot's deepest contact in the last step, zero where it had none
  std::vector<Vec3> foot_normal;
  std::vector<Vec3> slip_velocity;
  std::vector<double> wheel_angle;      // continuous [rad]
  std::vector<double> wheel_raw_angle;  // ODE's hinge angle in (-pi, pi] [rad]
  unsigned long rand_seed = 0;  // QuickStep's constraint reordering stream, kept per world (dRand)
  dSurfaceParameters surface{};

  Impl(const Robot& r, const ModelSpec& s, const TerrainOptions& t, const WorldOptions& o)
      : robot(r),
        spec(s),
        shape(t),
        options(o),
        legs(static_cast<int>(s.legs.size())),
        wheel_count(static_cast<int>(s.wheels.size())),
        chassis_sensor(legs + wheel_count),
        sensors(legs + wheel_count + 1),
        max_contacts(sensors * kContactsPerGeom),
        wheels(s.wheels.size()),
        links(s.legs.size()),
        joints(s.legs.size()),
        axles(s.wheels.size()),
        geoms(static_cast<std::size_t>(sensors)),
        feedback(static_cast<std::size_t>(max_contacts)),
        owner(static_cast<std::size_t>(max_contacts)),
        force(static_cast<std::size_t>(sensors)),
        force_sum(static_cast<std::size_t>(sensors)),
        foot_normal(s.legs.size()),
        slip_velocity(s.legs.size()),
        wheel_angle(s.wheels.size()),
        wheel_raw_angle(s.wheels.size()) {}

  void build_ground();
  void build_robot();
  bool wheel_contact(int side, dContactGeom& contact) const;
  void add_contact(const dContactGeom& found, int sensor, int& count);
  void collide(int& count);
};

void OdeWorld::Impl::build_ground() {
  space = dSimpleSpaceCreate(nullptr);
  plane = dCreatePlane(space, 0, 0, 1, 0);
  if (shape.options().kind != TerrainKind::kRough) return;
  // ODE's height field is y-up with local z along -world y after this rotation (x stays x)
  heights = shape.sample_grid();
  const int n = shape.samples();
  const double extent = shape.options().extent;
  field_data = dGeomHeightfieldDataCreate();
  dGeomHeightfieldDataBuildDouble(field_data, heights.data(), 0, extent, extent, n, n, 1.0, 0.0,
                                  0.5, 0);
  dGeomHeightfieldDataSetBounds(field_data, 0.0, std::max(1e-3, shape.options().bump_height));
  field = dCreateHeightfield(space, field_data, 1);
  dMatrix3 rot;
  dRFromAxisAndAngle(rot, 1, 0, 0, std::numbers::pi / 2);
  dGeomSetRotation(field, rot);
}

void OdeWorld::Impl::build_robot() {
  // chassis: box inertia about its centre of mass
  chassis = dBodyCreate(world);
  {
    dMass m;
    const Vec3 b = spec.chassis_size;
    dMassSetBoxTotal(&m, spec.chassis_mass, b.x, b.y, b.z);
    dBodySetMass(chassis, &m);
    dBodySetPosition(chassis, spec.chassis_com.x, spec.chassis_com.y, spec.chassis_com.z);
    dGeomID box = dCreateBox(nullptr, b.x, b.y, b.z);
    dGeomSetBody(box, chassis);
    dGeomSetOffsetWorldPosition(box, spec.chassis_centre.x, spec.chassis_centre.y,
                                spec.chassis_centre.z);
    geoms[chassis_sensor] = box;
    origin_local = Vec3{0, 0, spec.origin_height} - spec.chassis_com;
  }

  // wheels: cylinders about the body y axis, on hinges with velocity motors
  for (int s = 0; s < wheel_count; ++s) {
    const WheelModel& w = spec.wheels[s];
    dBodyID body = dBodyCreate(world);
    dMass m;
    const double across = w.mass * (3 * w.radius * w.radius + w.width * w.width) / 12;
    dMassSetParameters(&m, w.mass, 0, 0, 0, across, w.mass * w.radius * w.radius / 2, across, 0, 0,
                       0);
    dBodySetMass(body, &m);
    dBodySetPosition(body, w.centre.x, w.centre.y, w.centre.z);
    dGeomID cyl = dCreateCylinder(nullptr, w.radius, w.width);
    dGeomSetBody(cyl, body);
    dMatrix3 rot;
    dRFromAxisAndAngle(rot, 1, 0, 0, std::numbers::pi / 2);
    dGeomSetOffsetRotation(cyl, rot);
    geoms[legs + s] = cyl;
    wheels[s] = body;
    dJointID j = dJointCreateHinge(world, nullptr);
    dJointAttach(j, body, chassis);
    dJointSetHingeAnchor(j, w.centre.x, w.centre.y, w.centre.z);
    dJointSetHingeAxis(j, 0, 1, 0);
    dJointSetHingeParam(j, dParamFMax, w.max_torque);
    dJointSetHingeParam(j, dParamVel, 0);
    axles[s] = j;
  }

  // legs: yaw link, thigh, shank (with the foot sphere), each hinged to the previous body
  for (int i = 0; i < legs; ++i) {
    const LegModel& leg = spec.legs[i];
    dBodyID parent = chassis;
    for (int k = 0; k < 3; ++k) {
      const LinkModel& l = leg.links[k];
      dBodyID body = dBodyCreate(world);
      dMass m = rod_mass(l.mass, l.from, l.to, spec.link_radius);
      dBodySetMass(body, &m);
      const Vec3 mid = (l.from + l.to) * 0.5;
      dBodySetPosition(body, mid.x, mid.y, mid.z);
      links[i][k] = body;
      const JointModel& jm = leg.joints[k];
      dJointID j = dJointCreateHinge(world, nullptr);
      dJointAttach(j, body, parent);
      dJointSetHingeAnchor(j, jm.anchor.x, jm.anchor.y, jm.anchor.z);
      dJointSetHingeAxis(j, jm.axis.x, jm.axis.y, jm.axis.z);
      // hinge angles count from the initial stance: limits relative to q0
      const double pi = std::numbers::pi;
      dJointSetHingeParam(j, dParamLoStop, std::max(-pi, jm.min - jm.q0));
      dJointSetHingeParam(j, dParamHiStop, std::min(pi, jm.max - jm.q0));
      // the PD servo as an implicit velocity motor: the motor row's CFM 1/kd makes it a damper
      // of gain kd toward the target velocity, and FMax bounds the torque
      dJointSetHingeParam(j, dParamCFM, 1.0 / jm.gains.kd);
      dJointSetHingeParam(j, dParamFMax, jm.max_torque);
      dJointSetHingeParam(j, dParamVel, 0);
      joints[i][k] = j;
      parent = body;
    }
    dGeomID foot = dCreateSphere(nullptr, spec.foot_radius);
    dGeomSetBody(foot, links[i][2]);
    dGeomSetOffsetWorldPosition(foot, leg.foot_centre.x, leg.foot_centre.y, leg.foot_centre.z);
    geoms[i] = foot;
  }
}

// The deepest point of a wheel's rim below the ground, as one contact (a thin tyre): the lower
// rim sampled every 4 degrees up to 72 degrees from the bottom, against the terrain's analytic
// height (ODE's cylinder-height field collider loses contacts on bumps).
bool OdeWorld::Impl::wheel_contact(int side, dContactGeom& contact) const {
  const Vec3 c = to_vec3(dBodyGetPosition(wheels[side]));
  dVector3 a;
  dJointGetHingeAxis(axles[side], a);
  const Vec3 axis{a[0], a[1], a[2]};
  // "down" in the wheel's plane, and forward along it
  Vec3 down = Vec3{0, 0, -1} - axis * (-axis.z);
  const double len = norm3(down);
  if (len < 1e-6) return false;  // wheel lying flat
  down = down * (1 / len);
  const Vec3 forward = cross3(down, axis);
  const double r = spec.wheels[side].radius;
  double deepest = 0;
  Vec3 at{};
  // cos and sin of the sampling angles, once
  static const auto rim = [] {
    std::array<std::array<double, 2>, 37> t{};
    for (int k = -18; k <= 18; ++k) {
      const double th = k * std::numbers::pi / 45;
      t[k + 18] = {std::cos(th), std::sin(th)};
    }
    return t;
  }();
  // a point above the highest ground cannot be below it: no need to ask the terrain
  const double top = shape.max_height();
  for (const auto& [cos_th, sin_th] : rim) {
    const Vec3 p = c + (down * cos_th + forward * sin_th) * r;
    if (p.z >= top) continue;
    const double depth = shape.height(p.x, p.y) - p.z;
    if (depth > deepest) {
      deepest = depth;
      at = p;
    }
  }
  if (deepest <= 0) return false;
  // the terrain's normal by central differences
  const double e = 1e-3;
  const double gx = (shape.height(at.x + e, at.y) - shape.height(at.x - e, at.y)) / (2 * e);
  const double gy = (shape.height(at.x, at.y + e) - shape.height(at.x, at.y - e)) / (2 * e);
  const Vec3 n = Vec3{-gx, -gy, 1} * (1 / std::sqrt(gx * gx + gy * gy + 1));
  contact = dContactGeom{};
  contact.pos[0] = at.x;
  contact.pos[1] = at.y;
  contact.pos[2] = at.z;
  contact.normal[0] = n.x;
  contact.normal[1] = n.y;
  contact.normal[2] = n.z;
  contact.depth = deepest * n.z;
  contact.g1 = geoms[legs + side];
  return true;
}

void OdeWorld::Impl::add_contact(const dContactGeom& found, int sensor, int& count) {
  if (count >= max_contacts) return;
  dContact c{};
  c.surface = surface;
  c.geom = found;
  dJointID j = dJointCreateContact(world, contacts, &c);
  dJointAttach(j, dGeomGetBody(geoms[sensor]), nullptr);
  dJointSetFeedback(j, &feedback[count]);
  owner[count] = sensor;
  ++count;
}

// contacts of the robot with the ground, in a fixed order (deterministic)
void OdeWorld::Impl::collide(int& count) {
  count = 0;
  std::array<dContactGeom, kContactsPerGeom> found{};
  const double half = shape.options().extent / 2 - 0.5;
  const double top = shape.max_height();
  for (int g = 0; g < sensors; ++g) {
    if (g >= legs && g < chassis_sensor) {
      dContactGeom wheel{};
      if (wheel_contact(g - legs, wheel)) add_contact(wheel, g, count);
      continue;
    }
    if (g < legs) foot_normal[g] = {};
    // a geom wholly above the highest ground touches nothing (a foot in the air, the chassis):
    // no collision test, the same result
    dReal box[6];
    dGeomGetAABB(geoms[g], box);
    if (box[4] > top + kClearance) continue;
    const dReal* p = dGeomGetPosition(geoms[g]);
    const bool on_field = field && std::abs(p[0]) < half && std::abs(p[1]) < half;
    const int n = dCollide(geoms[g], on_field ? field : plane, kContactsPerGeom, found.data(),
                           sizeof(dContactGeom));
    if (g < legs) {
      double deepest = -1;
      for (int k = 0; k < n; ++k) {
        if (found[k].depth <= deepest) continue;
        deepest = found[k].depth;
        foot_normal[g] = to_vec3(found[k].normal);
      }
    }
    for (int k = 0; k < n; ++k) add_contact(found[k], g, count);
  }
}

OdeWorld::OdeWorld(const Robot& robot, const ModelSpec& spec, const TerrainOptions& terrain,
                   const WorldOptions& options)
    : impl_(std::make_unique<Impl>(robot, spec, terrain, options)),
      options_(options),
      direct_(options.solver == WorldSolver::kDirect ||
              (options.solver == WorldSolver::kAuto && spec.wheels.empty())) {
  if (!(options.step > 0) || !std::isfinite(options.step)) {
    throw std::invalid_argument("physics step must be a positive number of seconds");
  }
  if (options.solver_iterations < 1) {
    throw std::invalid_argument("solver_iterations must be at least 1");
  }
  init_ode_once();
  Impl& w = *impl_;
  w.world = dWorldCreate();
  w.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(w.world, dThreadingImplementationGetFunctions(w.threading),
                                       w.threading);
  dWorldSetGravity(w.world, 0, 0, -options.gravity);
  dWorldSetQuickStepNumIterations(w.world, options.solver_iterations);
  dWorldSetQuickStepW(w.world, options.solver_sor);
  dWorldSetCFM(w.world, 1e-9);
  dWorldSetERP(w.world, 0.2);
  dWorldSetContactSurfaceLayer(w.world, 1e-4);
  w.contacts = dJointGroupCreate(0);
  // soft contact from a spring and a damper: ERP = h k / (h k + c), CFM = 1 / (h k + c)
  const double hk = options.step * options.contact_stiffness;
  w.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  w.surface.mu = options.friction;
  w.surface.soft_erp = hk / (hk + options.contact_damping);
  w.surface.soft_cfm = 1.0 / (hk + options.contact_damping);
  w.build_ground();
  w.build_robot();
}

OdeWorld::~OdeWorld() {
  Impl& w = *impl_;
  for (dGeomID g : w.geoms) dGeomDestroy(g);
  dJointGroupDestroy(w.contacts);
  dWorldSetStepThreadingImplementation(w.world, nullptr, nullptr);
  dWorldDestroy(w.world);
  dThreadingFreeImplementation(w.threading);
  dSpaceDestroy(w.space);
  if (w.field_data) dGeomHeightfieldDataDestroy(w.field_data);
}

void OdeWorld::set_leg_servo(int leg, const JointAngles& q, const JointAngles& qd) {
  Impl& w = *impl_;
  const JointAngles now = joint_angles(leg);
  for (int k = 0; k < 3; ++k) {
    const JointModel& jm = w.spec.legs[leg].joints[k];
    const double target = std::clamp(q[k], jm.min, jm.max);
    // torque kd (vel - qd_now) = kp (q - q_now) + kd (qd - qd_now)
    const double vel = qd[k] + jm.gains.kp / jm.gains.kd * (target - now[k]);
    dJointSetHingeParam(w.joints[leg][k], dParamVel, vel);
  }
}

void OdeWorld::set_wheel_speeds(double left, double right) {
  Impl& w = *impl_;
  const std::array<double, 2> speed = {left, right};
  for (int s = 0; s < w.wheel_count; ++s) {
    const WheelModel& m = w.spec.wheels[s];
    dJointSetHingeParam(w.axles[s], dParamVel, speed[s]);
    if (m.no_load_speed <= 0) continue;
    // the motor's torque-speed curve at the present speed
    const double rate = std::abs(dJointGetHingeAngleRate(w.axles[s]));
    dJointSetHingeParam(w.axles[s], dParamFMax,
                        std::max(0.0, m.stall_torque * (1 - rate / m.no_load_speed)));
  }
}

void OdeWorld::step() {
  Impl& w = *impl_;
  int count = 0;
  w.collide(count);
  dRandSetSeed(w.rand_seed);
  if (direct_) {
    dWorldStep(w.world, options_.step);
  } else {
    dWorldQuickStep(w.world, options_.step);
  }
  w.rand_seed = dRandGetSeed();
  // ground reactions per sensor: the magnitude of the summed contact forces
  std::vector<Vec3>& sum = w.force_sum;
  std::fill(sum.begin(), sum.end(), Vec3{});
  for (int k = 0; k < count; ++k) sum[w.owner[k]] = sum[w.owner[k]] + to_vec3(w.feedback[k].f1);
  for (int g = 0; g < w.sensors; ++g) w.force[g] = norm3(sum[g]);
  // sliding at the feet: the shank's velocity at the sphere's point along the contact normal
  for (int i = 0; i < w.legs; ++i) {
    w.slip_velocity[i] = {};
    const Vec3 normal = w.foot_normal[i];
    if (dot3(normal, normal) == 0) continue;  // not touching
    // the ground's normal, upward (ODE's points into the first geom, the foot)
    const Vec3 n = normal.z < 0 ? normal * -1.0 : normal;
    const Vec3 at = to_vec3(dGeomGetPosition(w.geoms[i])) - n * w.spec.foot_radius;
    dVector3 v;
    dBodyGetPointVel(w.links[i][2], at.x, at.y, at.z, v);
    const Vec3 vel = to_vec3(v);
    w.slip_velocity[i] = vel - n * dot3(vel, n);
  }
  // wheel angles, continued across ODE's wrap at +-pi
  for (int s = 0; s < w.wheel_count; ++s) {
    const double raw = dJointGetHingeAngle(w.axles[s]);
    w.wheel_angle[s] += std::remainder(raw - w.wheel_raw_angle[s], 2 * std::numbers::pi);
    w.wheel_raw_angle[s] = raw;
  }
  dJointGroupEmpty(w.contacts);
  ++steps_;
}

JointAngles OdeWorld::joint_angles(int leg) const {
  JointAngles q{};
  for (int k = 0; k < 3; ++k) {
    q[k] = impl_->spec.legs[leg].joints[k].q0 + dJointGetHingeAngle(impl_->joints[leg][k]);
  }
  return q;
}

JointAngles OdeWorld::joint_rates(int leg) const {
  JointAngles qd{};
  for (int k = 0; k < 3; ++k) qd[k] = dJointGetHingeAngleRate(impl_->joints[leg][k]);
  return qd;
}

double OdeWorld::wheel_speed(int side) const {
  return dJointGetHingeAngleRate(impl_->axles[side]);
}

double OdeWorld::wheel_angle(int side) const {
  return impl_->wheel_angle[side];
}

double OdeWorld::foot_force(int leg) const {
  return impl_->force[leg];
}

Vec3 OdeWorld::foot_reaction(int leg) const {
  return impl_->force_sum[leg];
}

double OdeWorld::wheel_force(int side) const {
  return impl_->force[impl_->legs + side];
}

Vec3 OdeWorld::foot_centre(int leg) const {
  return to_vec3(dGeomGetPosition(impl_->geoms[leg]));
}

Vec3 OdeWorld::foot_slip_velocity(int leg) const {
  return impl_->slip_velocity[leg];
}

ChassisState OdeWorld::chassis() const {
  const Impl& w = *impl_;
  ChassisState s;
  dVector3 point, vel;
  dBodyGetRelPointPos(w.chassis, w.origin_local.x, w.origin_local.y, w.origin_local.z, point);
  dBodyGetRelPointVel(w.chassis, w.origin_local.x, w.origin_local.y, w.origin_local.z, vel);
  s.point = to_vec3(point);
  s.velocity = to_vec3(vel);
  s.origin = {point[0], point[1], point[2] - w.spec.origin_height};
  // z-y-x angles of the rotation matrix (ODE rows are 4 wide)
  const dReal* r = dBodyGetRotation(w.chassis);
  s.yaw = std::atan2(r[4], r[0]);
  s.pitch = std::asin(std::clamp(-r[8], -1.0, 1.0));
  s.roll = std::atan2(r[9], r[10]);
  s.up = {r[8], r[9], r[10]};
  return s;
}

Vec3 OdeWorld::joint_anchor(int leg, int joint) const {
  dVector3 a;
  dJointGetHingeAnchor(impl_->joints[leg][joint], a);
  return to_vec3(a);
}

Vec3 OdeWorld::joint_axis(int leg, int joint) const {
  dVector3 a;
  dJointGetHingeAxis(impl_->joints[leg][joint], a);
  return to_vec3(a);
}

double OdeWorld::body_mass() const {
  const Impl& w = *impl_;
  double total = 0;
  const auto add = [&](dBodyID b) {
    dMass m;
    dBodyGetMass(b, &m);
    total += m.mass;
  };
  add(w.chassis);
  for (dBodyID b : w.wheels) add(b);
  for (const auto& leg : w.links) {
    for (dBodyID b : leg) add(b);
  }
  return total;
}

int OdeWorld::body_count() const {
  const Impl& w = *impl_;
  int n = w.chassis ? 1 : 0;
  for (dBodyID b : w.wheels) n += b ? 1 : 0;
  for (const auto& leg : w.links) {
    for (dBodyID b : leg) n += b ? 1 : 0;
  }
  return n;
}

double OdeWorld::ground_height(double x, double y) const {
  return impl_->shape.height(x, y);
}

int OdeWorld::leg_count() const {
  return impl_->legs;
}

int OdeWorld::wheel_count() const {
  return impl_->wheel_count;
}

}  // namespace pedgait::ode
