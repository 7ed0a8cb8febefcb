#include "rigid/FrictionContact.h"

namespace legsim {

void softContactParameters(double k, double c, double h, double& erp, double& cfm) {
  erp = h * k / (h * k + c);
  cfm = 1.0 / (h * k + c);
}

}  // namespace legsim
