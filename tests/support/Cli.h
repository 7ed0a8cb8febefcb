#pragma once
// The legsim binary of this build, run from a test through the shell (redirections allowed).
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace legsim::testing {

// Runs `legsim ARGS` and returns its exit code.
inline int legsimCli(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(LEGSIM_BINARY) + " " + args).c_str()));
}

}  // namespace legsim::testing
