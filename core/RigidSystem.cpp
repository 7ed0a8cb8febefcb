#include "core/RigidSystem.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/Error.h"

namespace legsim {
namespace {

Vec3 toVec(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

Mat3 toMat(const dReal* r) {  // ODE stores 3x4 row-major rotation matrices
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
  return m;
}

}  // namespace

void initialiseOde() {
  // One initialisation per process before any world is made; a function-local static is
  // initialised once even when threads race here.
  static const bool initialised = dInitODE2(0) != 0;
  LEGSIM_ASSERT(initialised, "ODE failed to initialise");
}

namespace {
dWorldID createWorld() {
  initialiseOde();
  return dWorldCreate();
}
}  // namespace

RigidSystem::RigidSystem(const Vec3& gravity_W)
    : world_(createWorld()),
      threading_(dThreadingAllocateSelfThreadedImplementation()),
      gravity_(gravity_W) {
  LEGSIM_ASSERT(threading_ != nullptr, "ODE could not allocate a threading implementation");
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, gravity_W.x(), gravity_W.y(), gravity_W.z());
  // No hidden damping or auto-disable: every dissipation in legsim is an element that reports it.
  dWorldSetAutoDisableFlag(world_, 0);
  dWorldSetLinearDamping(world_, 0.0);
  dWorldSetAngularDamping(world_, 0.0);
  dWorldSetMaxAngularSpeed(world_, dInfinity);
}

RigidSystem::~RigidSystem() {
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

namespace {
void setOdeMass(dBodyID id, const BodyInertia& in, const std::string& name) {
  dMass m;
  if (!std::isfinite(in.mass) || !in.I_Com.allFinite() || !in.p_BCom.allFinite())
    throw NonFiniteState("body " + name + ": its mass or inertia is NaN or infinite");
  dMassSetZero(&m);
  // ODE requires the CoM at the body origin: inertia is given about the CoM.
  dMassSetParameters(&m, in.mass, 0, 0, 0, in.I_Com(0, 0), in.I_Com(1, 1), in.I_Com(2, 2),
                     in.I_Com(0, 1), in.I_Com(0, 2), in.I_Com(1, 2));
  LEGSIM_ASSERT(in.mass > 0.0 && dMassCheck(&m),
                "body " + name + ": inertia is not physically valid");
  dBodySetMass(id, &m);
}
}  // namespace

void RigidSystem::setInertia(int b, const BodyInertia& in) {
  Vec3 p = p_WB(b), w = angularVelocity(b);
  Mat3 R = R_WB(b);
  Vec3 v = pointVelocity(b, in.p_BCom);  // of the new centre of mass
  // ODE's dBodySetMass gives a kinematic body an inverse mass again; a shadow (an FE shaft's
  // epiphysis lending mass) stays kinematic with its new mass kept for when it is released.
  const bool kinematic = dBodyIsKinematic(bodies_[b].id) != 0;
  if (kinematic) dBodySetDynamic(bodies_[b].id);
  setOdeMass(bodies_[b].id, in, bodies_[b].name);
  if (kinematic) dBodySetKinematic(bodies_[b].id);
  bodies_[b].inertia = in;
  setPose(b, p, R);
  setVelocity(b, v, w);
}

int RigidSystem::addBody(const std::string& name, const BodyInertia& in, const Vec3& p_WB,
                         const Mat3& R_WB) {
  LEGSIM_ASSERT(in.mass > 0.0, "body " + name + " needs a positive mass");
  dBodyID id = dBodyCreate(world_);
  setOdeMass(id, in, name);
  dBodySetGyroscopicMode(id, 1);
  dBodySetData(id, reinterpret_cast<void*>(static_cast<intptr_t>(bodies_.size())));
  bodies_.push_back({name, id, in, -1, false});
  setPose(bodyCount() - 1, p_WB, R_WB);
  return bodyCount() - 1;
}

int RigidSystem::findBody(const std::string& name) const {
  for (int b = 0; b < bodyCount(); ++b)
    if (bodies_[b].name == name) return b;
  return -2;
}

Mat3 RigidSystem::R_WB(int b) const {
  return b == kGround ? Mat3::Identity() : toMat(dBodyGetRotation(bodies_[b].id));
}

Vec3 RigidSystem::comPosition(int b) const {
  return b == kGround ? Vec3::Zero() : toVec(dBodyGetPosition(bodies_[b].id));
}

Vec3 RigidSystem::p_WB(int b) const {
  if (b == kGround) return Vec3::Zero();
  return comPosition(b) - R_WB(b) * bodies_[b].inertia.p_BCom;
}

Vec3 RigidSystem::pointWorld(int b, const Vec3& p_BQ) const {
  if (b == kGround) return p_BQ;
  return comPosition(b) + R_WB(b) * (p_BQ - bodies_[b].inertia.p_BCom);
}

Vec3 RigidSystem::comVelocity(int b) const {
  return b == kGround ? Vec3::Zero() : toVec(dBodyGetLinearVel(bodies_[b].id));
}

Vec3 RigidSystem::angularVelocity(int b) const {
  return b == kGround ? Vec3::Zero() : toVec(dBodyGetAngularVel(bodies_[b].id));
}

double RigidSystem::pointMobility(int b, const Vec3& p_WQ, const Vec3& d_W) const {
  if (b == kGround || bodies_[b].captured || dBodyIsKinematic(bodies_[b].id)) return 0.0;
  const BodyInertia& in = bodies_[b].inertia;
  Mat3 R = R_WB(b);
  Vec3 rd = (p_WQ - comPosition(b)).cross(d_W);
  Vec3 rd_B = R.transpose() * rd;
  return 1.0 / in.mass + rd_B.dot(in.I_Com.ldlt().solve(rd_B));
}

Vec3 RigidSystem::pointVelocity(int b, const Vec3& p_BQ) const {
  if (b == kGround) return Vec3::Zero();
  Vec3 r = R_WB(b) * (p_BQ - bodies_[b].inertia.p_BCom);
  return comVelocity(b) + angularVelocity(b).cross(r);
}

void RigidSystem::setPose(int b, const Vec3& p_WB, const Mat3& R_WB) {
  // dBodySetRotation orthonormalises and normalises the quaternion, asserting on NaN.
  if (!p_WB.allFinite() || !R_WB.allFinite())
    throw NonFiniteState("body " + bodies_[b].name + ": its pose became NaN or infinite");
  dMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[4 * i + j] = R_WB(i, j);
    r[4 * i + 3] = 0.0;
  }
  dBodySetRotation(bodies_[b].id, r);
  Vec3 c = p_WB + R_WB * bodies_[b].inertia.p_BCom;
  dBodySetPosition(bodies_[b].id, c.x(), c.y(), c.z());
}

void RigidSystem::setVelocity(int b, const Vec3& v, const Vec3& w) {
  if (!v.allFinite() || !w.allFinite())
    throw NonFiniteState("body " + bodies_[b].name + ": its velocity became NaN or infinite");
  dBodySetLinearVel(bodies_[b].id, v.x(), v.y(), v.z());
  dBodySetAngularVel(bodies_[b].id, w.x(), w.y(), w.z());
}

void RigidSystem::setKinematic(int b, bool kinematic) {
  if (kinematic)
    dBodySetKinematic(bodies_[b].id);
  else
    dBodySetDynamic(bodies_[b].id);
}

void RigidSystem::setGravity(int b, bool on) { dBodySetGravityMode(bodies_[b].id, on ? 1 : 0); }

void RigidSystem::setCaptured(int b, bool on) {
  if (on) logAppliedForces(b);
  bodies_[b].captured = on;
}

void RigidSystem::logAppliedForces(int b) {
  if (bodies_[b].log >= 0) return;
  bodies_[b].log = static_cast<int>(logs_.size());
  logs_.emplace_back();
  logs_.back().forces.reserve(256);  // muscles, contacts and loads on one body in a step
}

void RigidSystem::beginForceLog(double h) {
  for (const Body& body : bodies_) {
    if (body.log < 0) continue;
    ForceLog& log = logs_[body.log];
    log.forces.clear();
    log.v0 = toVec(dBodyGetLinearVel(body.id));
    log.w0 = toVec(dBodyGetAngularVel(body.id));
    log.h = h;
  }
}

const RigidSystem::ForceLog* RigidSystem::forceLog(int b) const {
  return b == kGround || bodies_[b].log < 0 ? nullptr : &logs_[bodies_[b].log];
}

bool RigidSystem::gravityActs(int b) const {
  return b != kGround && dBodyGetGravityMode(bodies_[b].id) != 0;
}

void RigidSystem::record(int b, const Vec3& f, const Vec3& p, bool couple) {
  if (bodies_[b].log >= 0) logs_[bodies_[b].log].forces.push_back({f, p, couple});
}

void RigidSystem::addForceAtPoint(int b, const Vec3& f, const Vec3& p) {
  if (b == kGround) return;
  record(b, f, p, false);
  if (bodies_[b].captured) return;
  dBodyAddForceAtPos(bodies_[b].id, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
}

void RigidSystem::addTorque(int b, const Vec3& t) {
  if (b == kGround) return;
  record(b, t, Vec3::Zero(), true);
  if (bodies_[b].captured) return;
  dBodyAddTorque(bodies_[b].id, t.x(), t.y(), t.z());
}

double RigidSystem::kineticEnergy(int b) const {
  if (dBodyIsKinematic(bodies_[b].id)) return 0.0;  // prescribed bodies: their work is input work
  Vec3 v = comVelocity(b);
  Vec3 w_B = R_WB(b).transpose() * angularVelocity(b);
  return 0.5 * bodies_[b].inertia.mass * v.squaredNorm() +
         0.5 * w_B.dot(bodies_[b].inertia.I_Com * w_B);
}

double RigidSystem::kineticEnergy() const {
  double e = 0.0;
  for (int b = 0; b < bodyCount(); ++b) e += kineticEnergy(b);
  return e;
}

double RigidSystem::gravityPotential() const {
  double e = 0.0;
  for (int b = 0; b < bodyCount(); ++b) {
    if (dBodyIsKinematic(bodies_[b].id) || !dBodyGetGravityMode(bodies_[b].id)) continue;
    e -= bodies_[b].inertia.mass * gravity_.dot(comPosition(b));
  }
  return e;
}

Vec3 RigidSystem::linearMomentum() const {
  Vec3 p = Vec3::Zero();
  for (int b = 0; b < bodyCount(); ++b)
    if (!bodies_[b].captured) p += bodies_[b].inertia.mass * comVelocity(b);
  return p;
}

Vec3 RigidSystem::angularMomentum(const Vec3& p_WO) const {
  Vec3 h = Vec3::Zero();
  for (int b = 0; b < bodyCount(); ++b) {
    if (bodies_[b].captured) continue;
    Mat3 R = R_WB(b);
    Mat3 I_W = R * bodies_[b].inertia.I_Com * R.transpose();
    h += I_W * angularVelocity(b) +
         (comPosition(b) - p_WO).cross(bodies_[b].inertia.mass * comVelocity(b));
  }
  return h;
}

bool RigidSystem::finite() const {
  for (const auto& body : bodies_) {
    const dReal* arrays[] = {dBodyGetPosition(body.id), dBodyGetLinearVel(body.id),
                             dBodyGetAngularVel(body.id)};
    for (const dReal* a : arrays)
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(a[i])) return false;
    const dReal* q = dBodyGetQuaternion(body.id);
    for (int i = 0; i < 4; ++i)
      if (!std::isfinite(q[i])) return false;
  }
  return true;
}

}  // namespace legsim
