#pragma once
// Two error families (style.md §4): InputError for bad user input (a message that names the file,
// the key and what was expected), and LEGSIM_ASSERT for internal invariants (a bug in legsim).
#include <stdexcept>
#include <string>

namespace legsim {

// Bad input: scenario files, --set overrides, model data. The message is meant for the user.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that left the physically meaningful regime (NaN, energy growth). Carries the time it
// happened.
class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(double time, const std::string& why)
      : std::runtime_error("run diverged at t = " + std::to_string(time) + " s: " + why),
        time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

// A NaN or infinite value about to be handed to a dependency (ODE asserts and aborts on a NaN
// pose, quaternion or inertia). Thrown where it is found, with what and which body; Simulation
// turns it into a DivergenceError carrying the time.
class NonFiniteState : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds the standard input-error message: "<file>: <key>: expected <expected>, got <got>".
inline InputError inputError(const std::string& file, const std::string& key,
                             const std::string& expected, const std::string& got) {
  return InputError(file + ": " + key + ": expected " + expected + ", got " + got);
}

[[noreturn]] inline void assertionFailed(const char* cond, const char* file, int line,
                                         const std::string& msg) {
  throw std::logic_error(std::string("internal error (") + file + ":" + std::to_string(line) +
                         "): " + cond + ": " + msg);
}

}  // namespace legsim

#define LEGSIM_ASSERT(cond, msg) \
  ((cond) ? (void)0 : ::legsim::assertionFailed(#cond, __FILE__, __LINE__, (msg)))
