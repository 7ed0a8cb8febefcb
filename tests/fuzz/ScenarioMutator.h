#pragma once
// Seeded mutations of scenario text (docs/fuzzing.md): the edits that found the crashes and the
// accepted nonsense of issue 16 - a number made extreme, a line deleted, a table duplicated, a
// unit swapped, the text truncated, a byte flipped. The same (seed, text) gives the same mutant
// on every machine and compiler.
#include <cstdint>
#include <string>

namespace legsim::fuzz {

// splitmix64: small, fast and specified here, so a reported seed reproduces anywhere (the
// distributions of <random> differ between standard libraries).
class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : state_(seed) {}
  uint64_t next();
  // Uniform in [0, n), n > 0.
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }

 private:
  uint64_t state_;
};

// Applies 1 to 3 mutations to `text`, chosen by `random`.
std::string mutateScenario(std::string text, SeededRandom& random);

}  // namespace legsim::fuzz
