#pragma once
// Files compiled into the binary (cmake/Embed.cmake): shipped scenarios and model data, so that
// `legsim` runs from any directory.
#include <string>
#include <vector>

namespace legsim {

struct EmbeddedFile {
  const char* path;  // relative to the source tree, e.g. "scenarios/kajzer_shear_20kmh.toml"
  const char* text;
};

const std::vector<EmbeddedFile>& embeddedFiles();
// The text of an embedded file; throws InputError naming the path when absent.
std::string embeddedFile(const std::string& path);

}  // namespace legsim
