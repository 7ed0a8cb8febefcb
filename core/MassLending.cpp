#include "core/MassLending.h"

#include <algorithm>
#include <string>

#include "core/Error.h"
#include "core/Substructure.h"

namespace legsim {

namespace {

// Inertia of a point mass m at q about the frame's origin: m (|q|^2 E - q q^T).
Mat3 pointInertia(double m, const Vec3& q) {
  return m * (q.squaredNorm() * Mat3::Identity() - q * q.transpose());
}

// a + sign * b, both inertias in the same body frame.
BodyInertia combine(const BodyInertia& a, const BodyInertia& b, double sign) {
  BodyInertia out;
  out.mass = a.mass + sign * b.mass;
  LEGSIM_ASSERT(out.mass > 0.0, "a body lends more mass than it has");
  Vec3 first = a.mass * a.p_BCom + sign * b.mass * b.p_BCom;
  out.p_BCom = first / out.mass;
  Mat3 I_O =
      a.I_Com + pointInertia(a.mass, a.p_BCom) + sign * (b.I_Com + pointInertia(b.mass, b.p_BCom));
  out.I_Com = I_O - pointInertia(out.mass, out.p_BCom);
  return out;
}

Vec3 comOf(const BodyMotion& b) { return b.p_WB + b.R_WB * b.inertia.p_BCom; }

Mat3 inertiaWorld(const BodyMotion& b) { return b.R_WB * b.inertia.I_Com * b.R_WB.transpose(); }

}  // namespace

void writeInertia(double* p, const BodyInertia& in) {
  p[0] = in.mass;
  for (int j = 0; j < 3; ++j) p[1 + j] = in.p_BCom[j];
  for (int j = 0; j < 9; ++j) p[4 + j] = in.I_Com(j / 3, j % 3);
}

BodyInertia readInertia(const double* p) {
  BodyInertia in;
  in.mass = p[0];
  in.p_BCom = Vec3(p[1], p[2], p[3]);
  for (int j = 0; j < 9; ++j) in.I_Com(j / 3, j % 3) = p[4 + j];
  return in;
}

BodyInertia pointMassInertia(const std::vector<double>& m, const std::vector<Vec3>& q_B) {
  BodyInertia out;
  Vec3 first = Vec3::Zero();
  Mat3 I_O = Mat3::Zero();
  for (size_t j = 0; j < m.size(); ++j) {
    out.mass += m[j];
    first += m[j] * q_B[j];
    I_O += pointInertia(m[j], q_B[j]);
  }
  if (out.mass > 0.0) out.p_BCom = first / out.mass;
  out.I_Com = I_O - pointInertia(out.mass, out.p_BCom);
  return out;
}

BodyMotion lendMass(const BodyMotion& body, const BodyInertia& part) {
  BodyMotion out = body;
  out.inertia = combine(body.inertia, part, -1.0);
  out.v_WCom = body.v_WCom + body.w_WB.cross(comOf(out) - comOf(body));
  return out;
}

BodyMotion takeBackMass(const BodyMotion& body, const BodyInertia& part, const Vec3& P_W,
                        const Vec3& L_W) {
  const Vec3 c0 = comOf(body);
  Vec3 P = body.inertia.mass * body.v_WCom + P_W;
  Vec3 L = inertiaWorld(body) * body.w_WB + c0.cross(body.inertia.mass * body.v_WCom) + L_W;
  BodyMotion out = body;
  out.inertia = combine(body.inertia, part, 1.0);
  const Vec3 c1 = comOf(out);
  out.v_WCom = P / out.inertia.mass;
  out.w_WB = inertiaWorld(out).ldlt().solve(L - c1.cross(P));
  return out;
}

double motionEnergy(const BodyMotion& b, const Vec3& gravity_W) {
  return 0.5 * b.inertia.mass * b.v_WCom.squaredNorm() +
         0.5 * b.w_WB.dot(inertiaWorld(b) * b.w_WB) - b.inertia.mass * gravity_W.dot(comOf(b));
}

BodyMassLender::BodyMassLender(RigidSystem& sys, std::vector<Holder> holders)
    : sys_(sys), holders_(std::move(holders)) {}

const BodyMassLender::Holder* BodyMassLender::holderOf(int body) const {
  for (const Holder& h : holders_) {
    const auto& bodies = h.element->replacedBodies();
    if (std::find(bodies.begin(), bodies.end(), body) == bodies.end()) continue;
    LEGSIM_ASSERT(h.element->lendsMass(body),
                  h.element->name() + " moves a body that cannot lend mass");
    return &h;
  }
  return nullptr;
}

BodyMotion BodyMassLender::motion(int body) const {
  if (const Holder* h = holderOf(body)) return h->element->bodyMotion(body, h->history, h->state);
  LEGSIM_ASSERT(!sys_.captured(body), "a captured body without an active holder lends mass");
  return {sys_.inertia(body), sys_.p_WB(body), sys_.R_WB(body), sys_.comVelocity(body),
          sys_.angularVelocity(body)};
}

void BodyMassLender::setMotion(int body, const BodyMotion& m) {
  if (const Holder* h = holderOf(body)) {
    h->element->setBodyMotion(body, m, sys_, h->history, h->state);
    return;
  }
  sys_.setInertia(body, m.inertia);
  sys_.setVelocity(body, m.v_WCom, m.w_WB);
  if (std::find(changed_.begin(), changed_.end(), body) == changed_.end()) changed_.push_back(body);
}

double BodyMassLender::lend(int body, const BodyInertia& part) {
  BodyMotion before = motion(body), after = lendMass(before, part);
  setMotion(body, after);
  return motionEnergy(after, sys_.gravity()) - motionEnergy(before, sys_.gravity());
}

double BodyMassLender::takeBack(int body, const BodyInertia& part, const Vec3& P_W,
                                const Vec3& L_W) {
  BodyMotion before = motion(body), after = takeBackMass(before, part, P_W, L_W);
  setMotion(body, after);
  return motionEnergy(after, sys_.gravity()) - motionEnergy(before, sys_.gravity());
}

}  // namespace legsim

namespace legsim {

// Substructure (core/Substructure.h): an element that lends no mass is never asked to.
BodyMotion Substructure::bodyMotion(int b, const double*, const double*) const {
  LEGSIM_ASSERT(false, name() + " holds no lendable inertia of body " + std::to_string(b));
  return {};
}

void Substructure::setBodyMotion(int b, const BodyMotion&, RigidSystem&, double*, double*) const {
  LEGSIM_ASSERT(false, name() + " holds no lendable inertia of body " + std::to_string(b));
}

}  // namespace legsim
