#include "input/ComponentTest.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/RunProgress.h"
#include "input/Provenance.h"
#include "input/Scenario.h"
#include "substructures/MaterialRegistry.h"

namespace legsim {

namespace {

constexpr Dimension kDensity{{-3, 1, 0, 0}};  // kg/m^3
constexpr Dimension kRate{{0, 0, -1, 0}};     // 1/s

// Material overrides ([component_test.cortical] / .spongy): the keys of MaterialValues.cpp with
// their units; the dimensionless ones are plain numbers.
MaterialValues readMaterial(const TomlReader& t) {
  MaterialValues v;
  for (const std::string& key : t.keys()) {
    if (key == "density")
      v[key] = t.quantity(key, kDensity);
    else if (key == "youngs_modulus" || key == "yield_tension" || key == "yield_compression" ||
             key == "hardening_modulus")
      v[key] = t.quantity(key, dim::pressure);
    else if (key == "cowper_symonds_c")
      v[key] = t.quantity(key, kRate);
    else
      v[key] = t.number(key);  // poisson_ratio, cowper_symonds_p, failure_plastic_strain, ...
  }
  return v;
}

ShaftProfile boneProfile(const TomlReader& t) {
  const std::string bone = t.choice("bone", {"femur", "tibia", "fibula"});
  if (bone == "femur") return femurProfile();
  if (bone == "tibia") return tibiaProfile();
  return fibulaProfile();
}

void positive(const TomlReader& t, const std::string& key, double value, const char* expected) {
  if (!(value > 0.0)) t.fail(key, expected);
}

ThreePointBendingSpec readThreePointBending(const TomlReader& t) {
  ThreePointBendingSpec s;
  s.profile = boneProfile(t);
  s.span = t.quantity("span", dim::length);
  s.overhang = t.quantity("overhang", dim::length, s.overhang);
  const std::string dir = t.choice("load_direction", {"anterior-posterior", "lateral-medial"});
  s.loadAxis = dir == "anterior-posterior" ? 0 : 2;
  s.speed = t.quantity("speed", dim::velocity);
  s.rampTime = t.quantity("ramp_time", dim::time, s.rampTime);
  s.supportRadius = t.quantity("support_radius", dim::length, s.supportRadius);
  s.impactorRadius = t.quantity("impactor_radius", dim::length, s.impactorRadius);
  s.elementSize = t.quantity("element_size", dim::length, s.elementSize);
  if (s.elementSize < 2e-3 || s.elementSize > 10e-3)
    t.fail("element_size", "expected 2-10 mm (the sources use 4-8 mm)");
  s.maxDeflection = t.quantity("max_deflection", dim::length, s.maxDeflection);
  s.stopFraction = t.number("stop_fraction", s.stopFraction);
  s.recordEvery = t.integer("record_every", s.recordEvery);
  s.cfc = t.number("cfc", s.cfc);
  s.vtkInterval = t.quantity("vtk_interval", dim::time, 0.0);
  s.massScaling = t.boolean("mass_scaling", s.massScaling);
  s.contactStiffnessFactor = t.number("contact_stiffness_factor", s.contactStiffnessFactor);
  s.contactDamping = t.number("contact_damping", s.contactDamping);
  positive(t, "speed", s.speed, "expected a speed > 0");
  positive(t, "max_deflection", s.maxDeflection, "expected a length > 0");
  positive(t, "ramp_time", s.rampTime, "expected a time > 0");
  if (s.recordEvery < 1) t.fail("record_every", "expected an integer >= 1");
  if (!(s.stopFraction >= 0.0 && s.stopFraction < 1.0))
    t.fail("stop_fraction", "expected a number in [0, 1)");
  if (s.vtkInterval < 0.0) t.fail("vtk_interval", "expected a time >= 0 (0: no VTK output)");
  if (auto c = t.optionalTable("cortical")) s.cortical = readMaterial(*c);
  if (auto c = t.optionalTable("spongy")) s.spongy = readMaterial(*c);
  // Built once here so that a bad key or value names the file and the table.
  makeMaterial("cortical_bone", s.cortical, t.file() + ": " + t.dotted("cortical"));
  makeMaterial("spongy_bone", s.spongy, t.file() + ": " + t.dotted("spongy"));
  return s;
}

void writeChannels(const ThreePointBendingResult& r, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "time [s],impactor.deflection [m],impactor.force [N],impactor.force_cfc [N],"
         "supports.force [N]\n";
  char line[160];
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g\n", r.time[i], r.deflection[i],
                  r.force[i], r.filteredForce[i], r.supportForce[i]);
    out << line;
  }
}

nlohmann::json summaryJson(const ComponentTest& test, const ThreePointBendingResult& r,
                           double cpuSeconds) {
  const ThreePointBendingSpec& s = test.spec;
  nlohmann::json j;
  j["provenance"] = provenanceJson(test.source);
  j["scenario"] = test.file;
  j["values_used"] = valuesUsedJson(test.source);
  j["kind"] = "three_point_bending";
  j["bone"] = s.profile.bone;
  j["load_direction"] = s.loadAxis == 0 ? "anterior-posterior" : "lateral-medial";
  j["span_m"] = s.span;
  j["speed_m_per_s"] = s.speed;
  j["peak_force_N"] = r.filteredPeakForce;
  j["peak_force_cfc"] = s.cfc;
  j["unfiltered_peak_force_N"] = r.peakForce;
  j["deflection_at_peak_m"] = r.deflectionAtPeak;
  j["peak_moment_N_m"] = r.peakMoment;
  j["inertia_share_at_peak"] = r.inertiaShare;
  j["filtered_inertia_share_at_peak"] = r.filteredInertiaShare;
  j["hourglass_share_at_peak"] = r.hourglassShare;
  j["fractured"] = r.fractured;
  if (r.fractured) {
    j["fracture_time_s"] = r.firstErosionTime;
    j["fracture_offset_from_load_m"] = r.firstErosionOffset;
    j["fracture_side"] = r.firstErosionTension ? "tension" : "compression";
  }
  j["added_mass_share"] = r.addedMassShare;
  j["elements"] = r.elements;
  j["steps"] = r.steps;
  j["time_step_s"] = r.timeStep;
  j["cpu_seconds"] = cpuSeconds;
  return j;
}

}  // namespace

bool isComponentTest(const std::string& pathOrName) {
  std::string file;
  return scenarioTable(pathOrName, {}, file).contains("component_test");
}

ComponentTest loadComponentTest(const std::string& pathOrName,
                                const std::vector<std::string>& overrides) {
  ComponentTest test;
  const toml::table root = scenarioTable(pathOrName, overrides, test.file, &test.source);
  TomlReader r(root, test.file);
  const TomlReader t = r.table("component_test");
  t.choice("kind", {"three_point_bending"});
  test.spec = readThreePointBending(t);
  r.finish();
  return test;
}

ThreePointBendingResult runComponentTest(const ComponentTest& test, const std::string& outDir,
                                         bool quiet) {
  std::filesystem::create_directories(outDir);
  ThreePointBendingSpec spec = test.spec;
  if (spec.vtkInterval > 0.0) spec.vtkDirectory = outDir;
  const std::clock_t cpu0 = std::clock();
  RunProgress progress(threePointBendingEndTime(spec), quiet);
  const ThreePointBendingResult r =
      runThreePointBending(spec, [&](double t) { progress.update(t); });
  progress.finish();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  writeChannels(r, outDir + "/channels.csv");
  std::ofstream(outDir + "/summary.json") << summaryJson(test, r, cpu).dump(2) << "\n";
  std::ofstream log(outDir + "/run.log");
  log << provenanceLog(test.source) << "component test " << test.file
      << ": three-point bending of the " << spec.profile.bone << ", " << r.elements
      << " hexahedra, " << r.steps << " steps of " << r.timeStep << " s, " << cpu << " s CPU\n";
  return r;
}

}  // namespace legsim
