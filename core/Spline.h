#pragma once
// The cubic spline of OpenSim's SimmSpline (Forsythe, Malcolm & Moler 1977 end conditions: the
// end cubics match the cubics through the first and last four knots), extrapolated linearly. Used
// where legsim takes coupled joint kinematics from OpenSim models (Rajagopal 2016's walker knee
// and patella), so that positions and their derivatives agree with the source.
#include <vector>

namespace legsim {

class Spline {
 public:
  Spline(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;

 private:
  std::vector<double> x_, y_, b_, c_, d_;
};

}  // namespace legsim
