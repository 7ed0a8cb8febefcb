#include "substructures/ThreePointBending.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/Error.h"
#include "injury/CfcFilter.h"
#include "substructures/ExplicitDriver.h"
#include "substructures/FeModel.h"
#include "substructures/HexGeometry.h"
#include "substructures/MaterialRegistry.h"
#include "substructures/VtkWriter.h"

namespace legsim {

namespace {

// Splits the cortical elements thinner-walled than the loading point into parts of raised
// density (massScaling): the factor (t_load / t)^2 at the element's centroid, rounded to 1 %.
// Returns the added mass (kg).
double addScaledParts(const ThreePointBendingSpec& s, FeModelSpec& model) {
  std::vector<int>& cortical = model.mesh.elementSets["cortical"];
  const double density = makeMaterial("cortical_bone", s.cortical, model.where)->density();
  const double tLoad = s.profile.at(0.5).corticalThickness;
  std::map<int, std::vector<int>> byPercent;
  std::vector<int> kept;
  double added = 0.0;
  for (int e : cortical) {
    double y = 0.0;
    for (int n : model.mesh.hexes[e]) y += model.mesh.positions[3 * n + 1] / 8.0;
    const double t = s.profile.at(-y / s.profile.spanLength).corticalThickness;
    const int percent = static_cast<int>(std::lround(100.0 * (tLoad / t) * (tLoad / t)));
    if (percent <= 100) {
      kept.push_back(e);
      continue;
    }
    byPercent[percent].push_back(e);
    added += (percent / 100.0 - 1.0) * density *
             hexVolume(model.mesh.positions.data(), model.mesh.hexes[e]);
  }
  cortical = kept;
  for (auto& [percent, elements] : byPercent) {
    const std::string set = "cortical_mass_" + std::to_string(percent);
    model.mesh.elementSets[set] = elements;
    MaterialValues v = s.cortical;
    v["density"] = density * percent / 100.0;
    model.parts.push_back({set, "cortical_bone", v});
  }
  return added;
}

FeModel buildModel(const ThreePointBendingSpec& s, double& addedMass) {
  const double half = 0.5 * s.span + s.overhang;
  ShaftMeshSpec mesh;
  mesh.fromFraction = 0.5 - half / s.profile.spanLength;
  mesh.toFraction = 0.5 + half / s.profile.spanLength;
  mesh.elementSize = s.elementSize;
  mesh.circumferentialCells = s.circumferentialCells;
  FeModelSpec model;
  model.where = "three-point bending (" + s.profile.bone + ")";
  model.mesh = makeShaftMesh(s.profile, mesh);
  model.parts = shaftBoneParts(model.mesh, s.cortical, s.spongy);
  addedMass = s.massScaling ? addScaledParts(s, model) : 0.0;
  return FeModel(std::move(model));
}

// The two supports and the impactor as rigid cylinders across the shaft, each touching the outer
// surface without penetrating it: u is the coordinate along the load axis (the travel is toward
// -u); the impactor sits at u_c = max(u_n + reach), the supports at min(u_n - reach) over the outer
// nodes within a radius of its axial position. Returns the impactor's contact index.
int addCylinders(ExplicitDriver& driver, const FeModel& model, const ThreePointBendingSpec& s,
                 const Vec3& travel, double yMid) {
  const double e =
      model.elementMaterial(model.mesh().elementSets.at("cortical").front()).youngsModulus();
  const std::vector<int>& outer = model.mesh().nodeSets.at("outer");
  const double* x0 = model.referencePositions().data();
  auto touching = [&](double y, double radius, double side) {
    double uc = side > 0.0 ? -1e9 : 1e9;
    for (int n : outer) {
      const double dy = x0[3 * n + 1] - y;
      if (std::abs(dy) >= radius) continue;
      const double u = x0[3 * n + s.loadAxis], reach = std::sqrt(radius * radius - dy * dy);
      uc = side > 0.0 ? std::max(uc, u + reach) : std::min(uc, u - reach);
    }
    Vec3 p(0.0, y, 0.0);
    p[s.loadAxis] = uc;
    return p;
  };
  PenaltyContactSpec c;
  c.direction = s.loadAxis == 0 ? Vec3::UnitZ() : Vec3::UnitX();
  c.stiffness = s.contactStiffnessFactor * e * s.elementSize;
  c.damping = s.contactDamping;
  c.nodes = outer;
  c.radius = s.supportRadius;
  for (double side : {-0.5, 0.5}) {
    c.point = touching(yMid + side * s.span, s.supportRadius, -1.0);
    driver.addContact(c);
  }
  c.radius = s.impactorRadius;
  c.point = touching(yMid, s.impactorRadius, 1.0);
  c.velocity = travel * s.speed;
  c.rampTime = s.rampTime;
  return driver.addContact(c);
}

// Where and when the first element failed (reference centroid).
void recordFirstErosion(const FeModel& model, const ErosionEvent& ev, const Vec3& travel,
                        double yMid, ThreePointBendingResult& res) {
  res.fractured = true;
  res.firstErosionTime = ev.time;
  const double* x0 = model.referencePositions().data();
  Vec3 centroid = Vec3::Zero();
  for (int n : model.mesh().hexes[ev.index])
    centroid += Vec3(x0[3 * n], x0[3 * n + 1], x0[3 * n + 2]) / 8.0;
  res.firstErosionOffset = std::abs(centroid.y() - yMid);
  res.firstErosionTension = centroid.dot(travel) > 0.0;  // behind the shaft: the support side
}

void checkSpec(const ThreePointBendingSpec& s) {
  if (s.loadAxis != 0 && s.loadAxis != 2)
    throw inputError("three-point bending", "load_axis", "0 (x, A-P) or 2 (z, L-M)",
                     std::to_string(s.loadAxis));
  if (!(s.span > 0.0 && s.span < s.profile.spanLength))
    throw inputError("three-point bending", "span", "> 0 and below the bone's span",
                     std::to_string(s.span));
  if (!(s.speed > 0.0))
    throw inputError("three-point bending", "speed", "> 0 m/s", std::to_string(s.speed));
}

}  // namespace

double threePointBendingEndTime(const ThreePointBendingSpec& s) {
  return s.maxDeflection / s.speed + s.rampTime;
}

ThreePointBendingResult runThreePointBending(const ThreePointBendingSpec& s,
                                             const std::function<void(double)>& progress) {
  checkSpec(s);
  double addedMass = 0.0;
  const FeModel model = buildModel(s, addedMass);
  ExplicitDriver driver(model);
  const double yMid = -0.5 * s.profile.spanLength;
  Vec3 travel = Vec3::Zero();
  travel[s.loadAxis] = -1.0;  // impactor moves toward -axis, supports on the -axis side
  const int impactor = addCylinders(driver, model, s, travel, yMid);
  ThreePointBendingResult res;
  res.elements = model.elementCount();
  res.addedMassShare = addedMass / (model.totalMass() - addedMass);
  double dt = 0.95 * driver.stableTimeStep();
  res.timeStep = dt;
  const double tMax = threePointBendingEndTime(s);
  const double sampleInterval = s.recordEvery * dt;
  double nextSample = sampleInterval;
  std::unique_ptr<VtkWriter> vtk;
  if (!s.vtkDirectory.empty()) vtk = std::make_unique<VtkWriter>(s.vtkDirectory, s.profile.bone);
  double nextFrame = 0.0;
  while (driver.time() < tMax) {
    if (res.steps % 200 == 0) dt = std::min(dt, 0.95 * driver.stableTimeStep());
    if (vtk && driver.time() >= nextFrame) {
      vtk->writeFrame(model, driver.time(), driver.positions().data(), driver.velocities().data(),
                      driver.history().data());
      nextFrame += s.vtkInterval;
    }
    driver.step(dt);
    ++res.steps;
    if (progress) progress(driver.time());
    const double force = driver.contactForce(impactor).dot(travel);
    const double support = -(driver.contactForce(0) + driver.contactForce(1)).dot(travel);
    const double defl =
        (driver.time() < s.rampTime ? 0.5 * driver.time() * driver.time() / s.rampTime
                                    : driver.time() - 0.5 * s.rampTime) *
        s.speed;
    if (force > res.peakForce) {
      res.peakForce = force, res.deflectionAtPeak = defl;
      const FeEnergy en = driver.feEnergy();
      res.hourglassShare = en.internal > 0.0 ? en.hourglass / en.internal : 0.0;
      res.inertiaShare = std::abs(force - support);  // at the peak; divided by it below
    }
    if (driver.time() >= nextSample) {  // uniform samples for the CFC filter
      nextSample += sampleInterval;
      res.time.push_back(driver.time());
      res.deflection.push_back(defl);
      res.force.push_back(force);
      res.supportForce.push_back(support);
    }
    if (!res.fractured && !driver.erosionLog().empty())
      recordFirstErosion(model, driver.erosionLog().front(), travel, yMid, res);
    if (res.fractured && force < s.stopFraction * res.peakForce) break;
  }
  res.inertiaShare = res.peakForce > 0.0 ? res.inertiaShare / res.peakForce : 0.0;
  if (s.cfc > 0.0 && res.time.size() > 2) {
    const double rate = 1.0 / (res.time[1] - res.time[0]);
    res.filteredForce = cfcFilter(res.force, rate, s.cfc);
    const auto peak = std::max_element(res.filteredForce.begin(), res.filteredForce.end());
    res.filteredPeakForce = *peak;
    const std::vector<double> support = cfcFilter(res.supportForce, rate, s.cfc);
    const double atPeak = support[static_cast<std::size_t>(peak - res.filteredForce.begin())];
    res.filteredInertiaShare = std::abs(*peak - atPeak) / *peak;
  } else {
    res.filteredForce = res.force;
    res.filteredPeakForce = res.peakForce;
    res.filteredInertiaShare = res.inertiaShare;
  }
  res.peakMoment = res.filteredPeakForce * s.span / 4.0;
  return res;
}

}  // namespace legsim
