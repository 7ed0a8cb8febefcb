#pragma once
// Component-test scenarios (docs/scenario-format.md, [component_test]): one bone tested on its
// own, outside the lower-limb model. Kind "three_point_bending" (issue 4, item 8): the FE shaft
// of substructures/ThreePointBending.h.
#include <string>
#include <vector>

#include "core/ScenarioSource.h"
#include "substructures/ThreePointBending.h"

namespace legsim {

struct ComponentTest {
  std::string file;       // where it was read from, for messages and the log
  ScenarioSource source;  // its hash and overrides, for the outputs' provenance
  ThreePointBendingSpec spec;
};

// Whether the scenario (a path or a built-in name) has a [component_test] table.
bool isComponentTest(const std::string& pathOrName);

// Reads the [component_test] table after applying the "key=value" overrides. Throws InputError.
ComponentTest loadComponentTest(const std::string& pathOrName,
                                const std::vector<std::string>& overrides = {});

// Runs the test and writes channels.csv, summary.json and run.log to outDir, plus the VTK series
// when the scenario asks for it (vtk_interval > 0); its progress on stderr unless `quiet`.
ThreePointBendingResult runComponentTest(const ComponentTest& test, const std::string& outDir,
                                         bool quiet = true);

}  // namespace legsim
