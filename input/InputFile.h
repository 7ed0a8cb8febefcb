#pragma once
// Reading an input file (scenario, sweep, data table, reference curve) with the checks every
// reader needs: a regular file (not /dev/zero, a FIFO or a directory) of bounded size, so that no
// path given on the command line or in a scenario can hang legsim or exhaust its memory.
#include <optional>
#include <string>

namespace legsim {

// Largest input file read, bytes: 16 MiB [U: the largest shipped input, the Soni 2006 muscle table
// data/muscles/soni2006_set_a.csv, is 13 kB and a reference curve sampled at 10 kHz over 1 s is
// about 0.3 MB; 16 MiB leaves room for 50 times that and bounds memory and parse time].
constexpr long long kMaxInputFileBytes = 16LL << 20;

// Largest run output read back as input (channels.csv for `legsim rate` and `export-mme`): 1 GiB
// [U: a 600 ms run recorded every 0.1 ms with 500 channels is about 40 MB; the bound only keeps a
// wrong path from exhausting memory].
constexpr long long kMaxChannelsFileBytes = 1LL << 30;

// The text of `path`, or nullopt when nothing exists there (the caller may then try a built-in
// name). Throws InputError "<what> <path>: ..." for a path that is not a regular file, one larger
// than maxBytes, or one that cannot be read.
std::optional<std::string> readInputFile(const std::string& path, const std::string& what,
                                         long long maxBytes = kMaxInputFileBytes);

// Refuses a name that becomes part of a file path under an output directory (an ISO-MME test
// name) unless it is one plain file-name component: not empty, no '/' or '\\', not "." or "..",
// no control characters. Throws InputError "<what> \"<name>\": ...", so that output stays
// under --out.
void checkFileNameComponent(const std::string& name, const std::string& what);

}  // namespace legsim
