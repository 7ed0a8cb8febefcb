#pragma once
// The continuous non-rigid state of a run (muscle activations now; tendon lengths and FE nodes
// later) as one vector, advanced over each rigid step [t, t + h] by SUNDIALS ARKODE (ERKStep,
// adaptive explicit Runge-Kutta) while the rigid state is held at the step's start. Lock-step
// coupling: the forces of step n use the continuous state at t_n, then both advance (design.md §2).
#include <functional>
#include <memory>
#include <vector>

namespace legsim {

class ContinuousState {
 public:
  // rhs(t, y, ydot) over the whole vector; tolerances relative and absolute.
  using Rhs = std::function<void(double t, const double* y, double* ydot)>;
  ContinuousState(std::vector<double> y0, Rhs rhs, double relTol = 1e-6, double absTol = 1e-8);
  ~ContinuousState();
  ContinuousState(const ContinuousState&) = delete;
  ContinuousState& operator=(const ContinuousState&) = delete;

  int size() const { return static_cast<int>(y_.size()); }
  const double* data() const { return y_.data(); }
  // Advances from the current time to t1 (> current). Throws DivergenceError on failure.
  void advance(double t1);

 private:
  struct Arkode;
  std::vector<double> y_;
  Rhs rhs_;
  double t_ = 0.0;
  std::unique_ptr<Arkode> ark_;
};

}  // namespace legsim
