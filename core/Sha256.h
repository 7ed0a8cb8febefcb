#pragma once
// SHA-256 (FIPS 180-4), for the provenance of outputs: the hash of the scenario or sweep text a
// run read. legsim links no crypto library, and this is the only hash it needs.
#include <string>
#include <string_view>

namespace legsim {

// The SHA-256 digest of `data` as 64 lower-case hex digits.
std::string sha256Hex(std::string_view data);

}  // namespace legsim
