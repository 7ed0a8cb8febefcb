#include "core/ContinuousState.h"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <string>

#include "core/Error.h"

namespace legsim {

struct ContinuousState::Arkode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  ~Arkode() {
    if (mem) ERKStepFree(&mem);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {
int rhsAdapter(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* rhs = static_cast<ContinuousState::Rhs*>(user);
  (*rhs)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}
}  // namespace

ContinuousState::ContinuousState(std::vector<double> y0, Rhs rhs, double relTol, double absTol)
    : y_(std::move(y0)), rhs_(std::move(rhs)), ark_(std::make_unique<Arkode>()) {
  if (y_.empty()) return;
  LEGSIM_ASSERT(SUNContext_Create(nullptr, &ark_->ctx) == 0, "SUNDIALS context");
  // The vector wraps our buffer: no copies between steps.
  ark_->y = N_VMake_Serial(static_cast<sunindextype>(y_.size()), y_.data(), ark_->ctx);
  ark_->mem = ERKStepCreate(rhsAdapter, 0.0, ark_->y, ark_->ctx);
  LEGSIM_ASSERT(ark_->mem != nullptr, "ERKStepCreate failed");
  ERKStepSetUserData(ark_->mem, &rhs_);
  ERKStepSStolerances(ark_->mem, relTol, absTol);
  ERKStepSetMaxNumSteps(ark_->mem, 100000);
  ERKStepSetMaxErrTestFails(ark_->mem, 20);
}

ContinuousState::~ContinuousState() = default;

void ContinuousState::advance(double t1) {
  if (y_.empty()) {
    t_ = t1;
    return;
  }
  ERKStepSetStopTime(ark_->mem, t1);
  sunrealtype tret = t_;
  int flag = ERKStepEvolve(ark_->mem, t1, ark_->y, &tret, ARK_NORMAL);
  if (flag < 0)
    throw DivergenceError(
        t_, "the continuous-state integrator (ARKODE) failed with flag " + std::to_string(flag));
  t_ = t1;
}

}  // namespace legsim
