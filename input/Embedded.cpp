#include "input/Embedded.h"

#include "core/Error.h"

namespace legsim {

std::string embeddedFile(const std::string& path) {
  for (const auto& f : embeddedFiles())
    if (path == f.path) return f.text;
  throw InputError("no built-in file " + path);
}

}  // namespace legsim
