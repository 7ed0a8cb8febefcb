#include "core/Spline.h"

#include "core/Error.h"

namespace legsim {

Spline::Spline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), b_(x_.size()), c_(x_.size()), d_(x_.size()) {
  const size_t n = x_.size();
  LEGSIM_ASSERT(n >= 2 && n == y_.size(), "a spline needs at least two knots, one y per x");
  auto &b = b_, &c = c_, &d = d_;
  const auto &X = x_, &Y = y_;
  if (n == 2) {
    b[0] = b[1] = (Y[1] - Y[0]) / (X[1] - X[0]);
    return;
  }
  const size_t nm1 = n - 1, nm2 = n - 2;
  d[0] = X[1] - X[0];
  c[1] = (Y[1] - Y[0]) / d[0];
  for (size_t i = 1; i < nm1; ++i) {
    d[i] = X[i + 1] - X[i];
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (Y[i + 1] - Y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  b[0] = -d[0];
  b[nm1] = -d[nm2];
  c[0] = c[nm1] = 0.0;
  if (n > 3) {  // end conditions from the cubics through the end knots
    double d31 = X[3] - X[1], d20 = X[2] - X[0], d1 = X[nm1] - X[n - 3], d2 = X[nm2] - X[n - 4];
    double d30 = X[3] - X[0], d3 = X[nm1] - X[n - 4];
    c[0] = (c[2] / d31 - c[1] / d20) * d[0] * d[0] / d30;
    c[nm1] = -(c[nm2] / d1 - c[n - 3] / d2) * d[nm2] * d[nm2] / d3;
  }
  for (size_t i = 1; i < n; ++i) {  // forward elimination
    double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  c[nm1] /= b[nm1];
  for (size_t j = 0; j < nm1; ++j) {  // back substitution
    size_t i = nm2 - j;
    c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
  }
  b[nm1] = (Y[nm1] - Y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
  for (size_t i = 0; i < nm1; ++i) {
    b[i] = (Y[i + 1] - Y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[nm1] *= 3.0;
  d[nm1] = d[nm2];
}

double Spline::operator()(double q) const {
  const size_t n = x_.size();
  if (q < x_[0]) return y_[0] + (q - x_[0]) * b_[0];
  if (q > x_[n - 1]) return y_[n - 1] + (q - x_[n - 1]) * b_[n - 1];
  size_t k = 0;
  while (k < n - 2 && q > x_[k + 1]) ++k;
  double dx = q - x_[k];
  return y_[k] + dx * (b_[k] + dx * (c_[k] + dx * d_[k]));
}

}  // namespace legsim
