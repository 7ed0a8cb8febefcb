#pragma once
// Three-point bending of a bone shaft (issue 4, item 8, FE side): the shaft mesh on two rigid
// cylindrical supports, a rigid cylindrical impactor at mid-span driven at a constant speed
// (after a short linear ramp), frictionless penalty contact. Records impactor force against
// impactor displacement, the peak force, and where and when elements first erode.
#include <functional>
#include <string>
#include <vector>

#include "core/Math.h"
#include "substructures/MaterialRegistry.h"
#include "substructures/ShaftMesh.h"

namespace legsim {

struct ThreePointBendingSpec {
  ShaftProfile profile;
  double span = 0.25;        // between the support axes, centred at mid-shaft (fraction 0.5), m
  double overhang = 0.012;   // mesh beyond each support, m
  int loadAxis = 2;          // direction of impactor travel: 0 = x (A-P: from anterior, -x),
                             // 2 = z (L-M: from the lateral side of a right leg, -z)
  double speed = 1.5;        // impactor speed, m/s
  double rampTime = 0.5e-3;  // speed ramp, s
  double supportRadius = 0.0125;   // m
  double impactorRadius = 0.0125;  // m
  double elementSize = 0.006;      // m
  int circumferentialCells = 0;
  MaterialValues cortical;              // overrides of cortical_bone (e.g. rate_scale)
  MaterialValues spongy;                // overrides of spongy_bone
  double contactStiffnessFactor = 0.1;  // per-node penalty stiffness / (E h), 1
  double contactDamping = 0.2;          // fraction of critical (penalty contact damping), 1
  double maxDeflection = 0.03;          // stop, m
  double stopFraction = 0.5;  // stop once the force fell below this fraction of the peak after
                              // the first erosion, 1
  int recordEvery = 20;       // sample interval, in initial time steps
  double cfc = 600.0;         // SAE J211 channel class of the filtered force, Hz; 0: none
  // Mass scaling of the thin-walled ends (LS-DYNA's DT2MS practice, docs/fe.md): a cortical element
  // whose wall is thinner than at the loading point gets its density raised by (t_load / t)^2, so
  // that its stable step (set by the wall layer, t / 3) is that of the loaded section.
  bool massScaling = false;
  std::string vtkDirectory;   // if set: a .vtu frame every vtkInterval and a .pvd index there
  double vtkInterval = 1e-3;  // s
};

struct ThreePointBendingResult {
  std::vector<double> time;           // s
  std::vector<double> deflection;     // impactor travel, m
  std::vector<double> force;          // impactor force along its travel, N
  std::vector<double> supportForce;   // sum of the support forces along the travel, N
  std::vector<double> filteredForce;  // `force` through the CFC filter, N
  double peakForce = 0.0;             // of the unfiltered force, N
  double filteredPeakForce = 0.0;     // of the CFC-filtered force (the measure the tests report), N
  double deflectionAtPeak = 0.0;      // m
  double peakMoment = 0.0;            // filteredPeakForce * span / 4, N*m
  // |impactor - support force| / impactor force at the (unfiltered) peak: the share of the
  // impactor force that goes into accelerating the bone, 1.
  double inertiaShare = 0.0;
  // The same from the CFC-filtered impactor and support forces at the filtered peak: the ringing
  // between the rigid cylinders averaged out, 1.
  double filteredInertiaShare = 0.0;
  double hourglassShare = 0.0;  // hourglass / internal energy at the peak, 1
  bool fractured = false;
  double firstErosionTime = -1.0;    // s
  double firstErosionOffset = 0.0;   // axial distance of the first eroded element's centroid
                                     // from the loading point, m
  bool firstErosionTension = false;  // on the side away from the impactor
  double addedMassShare = 0.0;       // mass added by massScaling / the physical mass, 1
  int elements = 0, steps = 0;
  double timeStep = 0.0;  // s
};

// The longest the test runs: the time to reach maxDeflection, s (it stops earlier after a
// fracture, once the force has dropped).
double threePointBendingEndTime(const ThreePointBendingSpec& spec);
// progress(t), when given, is called after every explicit step with the time reached, s.
ThreePointBendingResult runThreePointBending(const ThreePointBendingSpec& spec,
                                             const std::function<void(double)>& progress = {});

}  // namespace legsim
