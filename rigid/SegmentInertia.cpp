#include "rigid/SegmentInertia.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace legsim {

SegmentMass scaleSegment(const DeLevaSegment& s, double bodyMass, double stature) {
  SegmentMass m;
  m.mass = s.massFraction * bodyMass;
  m.length = s.lengthFraction * stature;
  m.com = s.comFraction * m.length;
  auto I = [&](double k) { return m.mass * (k * m.length) * (k * m.length); };
  m.inertia = Vec3(I(s.kTransverse), I(s.kLongitudinal), I(s.kSagittal));
  return m;
}

std::vector<PieceMass> splitSegment(const SegmentMass& s, const std::vector<double>& cuts) {
  const double L = s.length;
  // Quadratic mass per unit length rho(x) = a + b x + c x^2 on [0, L] whose zeroth, first and
  // second moments give the segment's mass, CoM and its smaller transverse inertia; whatever the
  // other transverse axis has more is radial gyration, spread in proportion to mass. (de Leva's
  // shank is more compact than a uniform rod, so a linear profile cannot match it.)
  const double axialI = std::min(s.inertia.x(), s.inertia.z());
  Eigen::Matrix3d A;
  Vec3 rhs(s.mass, s.mass * s.com, axialI + s.mass * s.com * s.com);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) A(k, j) = std::pow(L, k + j + 1) / (k + j + 1);
  const Vec3 coef = A.lu().solve(rhs);
  auto moment = [&](int k, double x) {  // integral of rho(u) u^k from 0 to x
    double sum = 0.0;
    for (int j = 0; j < 3; ++j) sum += coef[j] * std::pow(x, k + j + 1) / (k + j + 1);
    return sum;
  };
  for (double x = 0.0; x <= L * 1.000001; x += L / 20)
    LEGSIM_ASSERT(coef[0] + coef[1] * x + coef[2] * x * x > 0.0,
                  "negative density in segment split");
  const double radialX = (s.inertia.x() - axialI) / s.mass,
               radialZ = (s.inertia.z() - axialI) / s.mass;
  const double radialY = s.inertia.y() / s.mass;

  std::vector<double> edges{0.0};
  for (double c : cuts) edges.push_back(c * L);
  edges.push_back(L);
  std::vector<PieceMass> pieces;
  for (size_t i = 1; i < edges.size(); ++i) {
    double lo = edges[i - 1], hi = edges[i];
    double mass = moment(0, hi) - moment(0, lo);
    double com = (moment(1, hi) - moment(1, lo)) / mass;
    double rodI = (moment(2, hi) - moment(2, lo)) - mass * com * com;
    pieces.push_back(
        {mass, com, Vec3(rodI + mass * radialX, mass * radialY, rodI + mass * radialZ)});
  }
  return pieces;
}

}  // namespace legsim
