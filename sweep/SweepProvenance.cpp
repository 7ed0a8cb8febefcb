#include "sweep/SweepProvenance.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/Sha256.h"
#include "core/Version.h"

namespace legsim {
namespace {

using nlohmann::json;

// What a resume changes that the case plan (cases.csv) does not show.
void warnOnChange(const json& first, const json& now, const std::string& path) {
  const std::string was = first.value("legsim_version", "unknown"),
                    is = now["legsim_version"].get<std::string>();
  if (was != is)
    std::fprintf(stderr,
                 "legsim: warning: resuming a sweep started by legsim %s with legsim %s (%s): rows "
                 "from both versions will be in results.csv\n",
                 was.c_str(), is.c_str(), path.c_str());
  if (first.value("sweep_sha256", "") != now["sweep_sha256"].get<std::string>())
    std::fprintf(stderr,
                 "legsim: warning: %s changed since the sweep started (sha256 %s, now %s); its "
                 "cases are the same\n",
                 now["sweep_file"].get<std::string>().c_str(),
                 first.value("sweep_sha256", "").c_str(),
                 now["sweep_sha256"].get<std::string>().c_str());
}

void writeAtomically(const std::string& path, const json& j) {
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp, std::ios::binary | std::ios::trunc) << j.dump(2) << "\n";
  std::filesystem::rename(tmp, path);
}

}  // namespace

json sweepProvenance(const SweepSpec& spec) {
  return {{"schema", "legsim.sweep/1"},
          {"legsim_version", legsimVersion()},
          {"build_type", legsimBuildType()},
          {"sweep", spec.name},
          {"sweep_file", spec.file},
          {"sweep_sha256", spec.fileSha256},
          {"base", spec.base},
          {"base_file", spec.baseFile},
          {"base_sha256", sha256Hex(spec.baseText)},
          {"method", spec.method},
          {"cases", spec.cases.size()},
          {"overrides", spec.fixed}};
}

void recordSweepProvenance(const SweepSpec& spec, const std::string& dir, bool resume) {
  const std::string path = dir + "/sweep.json";
  json now = sweepProvenance(spec);
  std::ifstream in(path);
  if (!resume || !in) {
    if (resume)
      std::fprintf(stderr,
                   "legsim: warning: %s: none in the sweep being resumed (started by a legsim "
                   "without it); writing it for legsim %s\n",
                   path.c_str(), legsimVersion());
    writeAtomically(path, now);
    return;
  }
  json first = json::parse(in, nullptr, false);
  if (first.is_discarded() || !first.is_object()) {
    std::fprintf(stderr, "legsim: warning: %s: not JSON; writing it anew\n", path.c_str());
    writeAtomically(path, now);
    return;
  }
  warnOnChange(first, now, path);
  first["resumed"].push_back(
      {{"legsim_version", now["legsim_version"]}, {"sweep_sha256", now["sweep_sha256"]}});
  writeAtomically(path, first);
}

}  // namespace legsim
