#include "injury/KneeMeasures.h"

#include <algorithm>
#include <cmath>

namespace legsim {

KneeKinematics measureKnee(const RigidSystem& sys, const KneeFrames& k) {
  Mat3 R_WK = sys.R_WB(k.femur) * k.R_FK;
  Vec3 d_W = sys.p_WB(k.tibia) - sys.pointWorld(k.femur, k.p_FK);
  Vec3 d_K = R_WK.transpose() * d_W;
  Vec3 down_K = R_WK.transpose() * sys.R_WB(k.tibia) * Vec3(0, -1, 0);  // tibia axis, toward ankle
  KneeKinematics m;
  m.shearML = -k.lateralSign * d_K.z();  // + medial
  m.shearAP = d_K.x();
  // Grood & Suntay 1983 (J Biomech Eng 105:136) abduction-adduction: the angle between the tibia's
  // long axis and the femur's flexion axis, less 90 deg. Unlike a projection on the femur's coronal
  // plane it stays defined at any flexion (the seated knee passes 90 deg in a frontal crash).
  // down_K is a rotated unit vector: the clamp only absorbs rounding.
  m.bending = std::asin(std::clamp(k.lateralSign * down_K.z(), -1.0, 1.0));  // + valgus
  m.flexion = std::atan2(-down_K.x(), -down_K.y());                          // + ankle posterior
  // The femur's flexion axis in tibia axes; its angle about the tibia's long axis is the rotation.
  Vec3 e1_T = (R_WK.transpose() * sys.R_WB(k.tibia)).transpose() * Vec3::UnitZ();
  m.rotation = k.lateralSign * std::atan2(-e1_T.x(), e1_T.z());
  return m;
}

void KneeProbe::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({k_.name + ".shear_displacement", "m"});
  out.push_back({k_.name + ".shear_ap", "m"});
  out.push_back({k_.name + ".bending_angle", "rad"});
  out.push_back({k_.name + ".flexion", "rad"});
  out.push_back({k_.name + ".rotation", "rad"});
}

void KneeProbe::sample(const RigidSystem& sys, const std::vector<dJointFeedback>&,
                       double* out) const {
  KneeKinematics m = measureKnee(sys, k_);
  out[0] = m.shearML - init_.shearML;
  out[1] = m.shearAP - init_.shearAP;
  out[2] = m.bending - init_.bending;
  out[3] = m.flexion;
  out[4] = m.rotation - init_.rotation;
}

void LoadCellProbe::listChannels(std::vector<ChannelSpec>& out) const {
  out.push_back({name_ + ".axial_force", "N"});
  out.push_back({name_ + ".shear_ap", "N"});
  out.push_back({name_ + ".shear_ml", "N"});
  out.push_back({name_ + ".bending_moment", "N*m"});
  out.push_back({name_ + ".torsion", "N*m"});
}

void LoadCellProbe::sample(const RigidSystem& sys, const std::vector<dJointFeedback>& fb,
                           double* out) const {
  const dJointFeedback& w = fb[fixture_];
  Vec3 f(w.f2[0], w.f2[1], w.f2[2]), t(w.t2[0], w.t2[1], w.t2[2]);
  Vec3 s_W = sys.pointWorld(body_, p_BS_);
  Vec3 m_W = t + (sys.comPosition(body_) - s_W).cross(f);
  Mat3 R = sys.R_WB(body_);
  Vec3 f_B = R.transpose() * f, m_B = R.transpose() * m_W;
  out[0] = f_B.y();
  out[1] = f_B.x();
  out[2] = f_B.z();
  out[3] = std::hypot(m_B.x(), m_B.z());
  out[4] = m_B.y();
}

void BodyPositionProbe::listChannels(std::vector<ChannelSpec>& out) const {
  for (const auto& [name, b] : bodies_)
    for (const char* axis : {".x", ".y", ".z"}) out.push_back({name + axis, "m"});
}

void BodyPositionProbe::sample(const RigidSystem& sys, const std::vector<dJointFeedback>&,
                               double* out) const {
  for (const auto& [name, b] : bodies_) {
    Vec3 p = sys.p_WB(b);
    *out++ = p.x(), *out++ = p.y(), *out++ = p.z();
  }
}

}  // namespace legsim
