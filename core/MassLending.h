#pragma once
// Mass that moves between a rigid body and another element's nodes while that element is active
// (the knee fibres' interior nodes borrow theirs from their attachment bodies, ADRs 0014 and
// 0016). A body's inertia is held by ODE, or, while the body is a kinematic shadow, by the
// substructure that moves it (an FE shaft's epiphysis, which that element integrates in its own
// substeps). A MassLender sends each change to whoever holds the body; the same two functions
// below do the rigid-body part in both places, so that momentum is kept the same way.
#include <vector>

#include "core/RigidSystem.h"

namespace legsim {

class Substructure;

// A rigid body's mass properties and motion.
struct BodyMotion {
  BodyInertia inertia;
  Vec3 p_WB = Vec3::Zero();      // body-frame origin, m
  Mat3 R_WB = Mat3::Identity();  // orientation
  Vec3 v_WCom = Vec3::Zero();    // centre-of-mass velocity, m/s
  Vec3 w_WB = Vec3::Zero();      // angular velocity, rad/s (W axes)
};

// A BodyInertia as kInertiaDoubles doubles in an element's history: mass, centre of mass (body
// frame), I_Com by rows.
constexpr int kInertiaDoubles = 13;
void writeInertia(double* p, const BodyInertia& in);
BodyInertia readInertia(const double* p);

// Point masses m_j (kg) at body-frame points q_B[j] (m) as one inertia: their mass, their centre
// and their inertia about it (B axes).
BodyInertia pointMassInertia(const std::vector<double>& m, const std::vector<Vec3>& q_B);

// The body without `part` (an inertia in its frame): the pose and the velocity field are kept,
// so the part leaves with the momentum it had on the body.
BodyMotion lendMass(const BodyMotion& body, const BodyInertia& part);
// The body with `part` back, carrying linear momentum P_W (kg m/s) and angular momentum L_W about
// the world origin (kg m^2/s): the union moves as one rigid body with the sum of the momenta.
BodyMotion takeBackMass(const BodyMotion& body, const BodyInertia& part, const Vec3& P_W,
                        const Vec3& L_W);
// Kinetic energy plus gravity potential relative to the world origin, J.
double motionEnergy(const BodyMotion& body, const Vec3& gravity_W);

class MassLender {
 public:
  virtual ~MassLender() = default;
  // `part` leaves `body` (lendMass). Returns the change of the body's motionEnergy, J.
  virtual double lend(int body, const BodyInertia& part) = 0;
  // `part` comes back with its momentum (takeBackMass). Returns the energy change, J.
  virtual double takeBack(int body, const BodyInertia& part, const Vec3& P_W, const Vec3& L_W) = 0;
};

// The Simulation's lender (a test builds one on copies of the elements' slices): a body that an
// active substructure moves is changed in that element's state, any other in ODE.
class BodyMassLender final : public MassLender {
 public:
  struct Holder {
    const Substructure* element;  // active
    double* history;              // its slices of the history and the continuous state
    double* state;
  };
  BodyMassLender(RigidSystem& sys, std::vector<Holder> holders);
  double lend(int body, const BodyInertia& part) override;
  double takeBack(int body, const BodyInertia& part, const Vec3& P_W, const Vec3& L_W) override;
  // The ODE bodies whose centre of mass moved (their glue joints are to be set again: ODE keeps
  // joint offsets from the centre of mass).
  const std::vector<int>& changedRigidBodies() const { return changed_; }

 private:
  const Holder* holderOf(int body) const;
  BodyMotion motion(int body) const;
  void setMotion(int body, const BodyMotion& m);
  RigidSystem& sys_;
  std::vector<Holder> holders_;
  std::vector<int> changed_;
};

}  // namespace legsim
