// libFuzzer entry (clang, -fsanitize=fuzzer; LEGSIM_FUZZ=ON). An exception other than the
// legitimate ones escapes and terminates: libFuzzer reports it as a crash with the input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ScenarioFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  legsim::fuzz::runScenarioText(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
