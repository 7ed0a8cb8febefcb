#pragma once
// What built this legsim, for the provenance of every output (summary.json, run.log, report.html,
// a sweep's sweep.json) and `legsim --version`. Defined in a file generated at build time
// (cmake/Version.cmake).

namespace legsim {

// `git describe --always --dirty --tags` of the source tree when it was built, e.g.
// "3a69dfe-dirty"; "<project version> (not a git checkout)" without git or a .git.
const char* legsimVersion();
// CMAKE_BUILD_TYPE of the build: "Release", "Debug", ...
const char* legsimBuildType();

}  // namespace legsim
