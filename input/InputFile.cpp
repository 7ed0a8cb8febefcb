#include "input/InputFile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.h"

namespace legsim {

std::optional<std::string> readInputFile(const std::string& path, const std::string& what,
                                         long long maxBytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (ec || !fs::exists(status)) return std::nullopt;
  if (!fs::is_regular_file(status))
    throw InputError(what + " " + path +
                     ": not a regular file (a directory, device or pipe); expected a text file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(what + " " + path + ": cannot read its size: " + ec.message());
  if (static_cast<long long>(size) > maxBytes)
    throw InputError(what + " " + path + ": " + std::to_string(size) +
                     " bytes; expected a text file of at most " + std::to_string(maxBytes >> 20) +
                     " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + " " + path + ": cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void checkFileNameComponent(const std::string& name, const std::string& what) {
  const bool control = std::any_of(name.begin(), name.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  if (name.empty() || name == "." || name == ".." || control ||
      name.find_first_of("/\\") != std::string::npos)
    throw InputError(
        what + " \"" + name +
        "\": expected a plain file name (letters, digits, '_', '-', '.'), without '/', "
        "'\\' or \"..\", so that the files stay under --out");
}

}  // namespace legsim
