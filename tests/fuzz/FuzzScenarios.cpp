// The seeded mutation driver (docs/fuzzing.md). Without file arguments: mutants of the shipped
// scenarios, input i = mutateScenario(seed scenario i mod n, SeededRandom(seed, i)), run through
// the fuzz target; with files or folders: each .toml in them, as they are (the regressions).
// A finding is an exception other than InputError and DivergenceError (reported, the run goes
// on), a crash or sanitizer report (the input's index is printed as the process dies) or an
// input that runs longer than --timeout (a hang: reported, then the process exits).
//
//   legsim_fuzz_scenarios [--inputs N] [--first K] [--seed S] [--timeout SECONDS]
//                         [--max-time SECONDS] [--save DIR] [--progress N] [FILE|DIR]...
// --max-time stops after the inputs that fit (CI's budget); the count run is printed, and the
// same --seed and --first give the same inputs again.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ScenarioFuzzTarget.h"
#include "ScenarioMutator.h"
#include "input/Embedded.h"
#include "input/Scenario.h"

#if defined(__SANITIZE_ADDRESS__)
#define LEGSIM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LEGSIM_ASAN 1
#endif
#endif
#ifdef LEGSIM_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace fs = std::filesystem;
using namespace legsim::fuzz;

namespace {

struct Options {
  long inputs = 1000, first = 0;
  uint64_t seed = 1;
  double timeout = 10.0;  // s per input [U: the slowest shipped input takes well under 1 s]
  double maxTime = 0.0;   // s for the whole run, 0 no limit
  long progress = 0;
  std::string saveDir;
  std::vector<std::string> paths;
};

struct Input {
  std::string name, text;
  long index = 0;  // the mutant's index (--first), or the file's position
};

// The input running now, for the crash and hang reports. Its name ("<seed scenario> #<index>" or
// the file's path) is read by a signal handler: a lock-free atomic. The watchdog reads the input
// under the mutex, which the loop holds only to swap it.
std::atomic<const char*> gName{""};
std::mutex gRunningMutex;
const Input* gRunning = nullptr;
double gStarted = 0;  // s

void writeText(const char* s) {
  size_t n = 0;
  while (s[n] != '\0') ++n;
  (void)!write(2, s, n);
}

// A crash or a sanitizer report ends the process: say which input it was (with --save, its text
// is left in DIR/current.toml).
void reportDyingInput() {
  writeText("fuzz: the process died on input ");
  writeText(gName.load());
  writeText("\n");
}

extern "C" void onFatalSignal(int sig) {
  reportDyingInput();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void installCrashReports() {
  for (int sig : {SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGILL}) std::signal(sig, onFatalSignal);
#ifdef LEGSIM_ASAN
  __sanitizer_set_death_callback(reportDyingInput);
#endif
}

// Steady clock, s.
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void save(const Options& o, const std::string& file, const std::string& text) {
  if (o.saveDir.empty()) return;
  std::ofstream(fs::path(o.saveDir) / file, std::ios::binary | std::ios::trunc) << text;
}

void setRunning(const Input* in) {
  std::lock_guard<std::mutex> lock(gRunningMutex);
  gName = in ? in->name.c_str() : "";
  gRunning = in;
  gStarted = now();
}

// A hang ends the run: the input is stuck inside the model build or the step.
void startWatchdog(const Options& o) {
  std::thread([&o] {
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      std::lock_guard<std::mutex> lock(gRunningMutex);
      if (!gRunning || now() - gStarted < o.timeout) continue;
      std::cerr << "fuzz: HANG: input " << gRunning->name << " ran longer than " << o.timeout
                << " s\n";
      save(o, "hang-" + std::to_string(gRunning->index) + ".toml", gRunning->text);
      std::_Exit(3);
    }
  }).detach();
}

// The lower-limb scenarios shipped in the binary (component tests have another reader).
std::vector<Input> seedScenarios() {
  std::vector<Input> seeds;
  for (const auto& s : legsim::builtinScenarios()) {
    std::string text = legsim::embeddedFile(s.path);
    if (text.find("[component_test]") == std::string::npos) seeds.push_back({s.name, text});
  }
  return seeds;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Input> files(const std::vector<std::string>& paths) {
  std::vector<fs::path> found;
  for (const auto& p : paths) {
    if (!fs::is_directory(p))
      found.push_back(p);
    else
      for (const auto& e : fs::directory_iterator(p))
        if (e.path().extension() == ".toml") found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<Input> out;
  for (const auto& f : found)
    out.push_back({f.string(), readAll(f), static_cast<long>(out.size())});
  return out;
}

// The inputs of a run: the files given, or mutants made one at a time (100 000 of them would not
// fit in memory at once).
class Inputs {
 public:
  explicit Inputs(const Options& o) : o_(o), mutants_(o.paths.empty()) {
    if (mutants_)
      seeds_ = seedScenarios();
    else
      files_ = files(o.paths);
  }
  long count() const { return mutants_ ? o_.inputs : static_cast<long>(files_.size()); }
  Input at(long k) const {
    if (!mutants_) return files_[k];
    const long i = o_.first + k;
    const Input& s = seeds_[static_cast<size_t>(i) % seeds_.size()];
    SeededRandom random((o_.seed << 32) ^ static_cast<uint64_t>(i));
    return {s.name + " #" + std::to_string(i), mutateScenario(s.text, random), i};
  }

 private:
  const Options& o_;
  bool mutants_;
  std::vector<Input> seeds_, files_;
};

void addOptions(CLI::App& app, Options& o) {
  app.add_option("--inputs", o.inputs, "mutants to run");
  app.add_option("--first", o.first, "index of the first mutant");
  app.add_option("--seed", o.seed, "seed of the mutations");
  app.add_option("--timeout", o.timeout, "s one input may take before it counts as a hang");
  app.add_option("--max-time", o.maxTime, "s for the whole run (0: no limit)");
  app.add_option("--progress", o.progress, "a progress line every N inputs");
  app.add_option("--save", o.saveDir, "folder for the inputs of the findings");
  app.add_option("paths", o.paths, ".toml files or folders of them, run as they are");
}

struct Counts {
  long refused = 0, diverged = 0, ran = 0, findings = 0;
};

// One input through the target; an exception that is not a legitimate outcome is a finding.
// With --save, the input is written first to current.toml: a crash leaves it there.
void runOne(const Options& o, const Input& in, Counts& c) {
  save(o, "current.toml", in.text);
  setRunning(&in);
  try {
    switch (runScenarioText(in.text)) {
      case Outcome::Refused:
        ++c.refused;
        break;
      case Outcome::Diverged:
        ++c.diverged;
        break;
      case Outcome::Ran:
        ++c.ran;
        break;
    }
  } catch (const std::exception& e) {
    ++c.findings;
    std::cerr << "fuzz: FINDING: input " << in.name << ": " << e.what() << "\n";
    save(o, "finding-" + std::to_string(in.index) + ".toml", in.text);
  }
  setRunning(nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"legsim_fuzz_scenarios: the seeded scenario fuzzer (docs/fuzzing.md)"};
  addOptions(app, o);
  CLI11_PARSE(app, argc, argv);
  const Inputs inputs(o);
  if (!o.saveDir.empty()) fs::create_directories(o.saveDir);
  installCrashReports();
  startWatchdog(o);
  Counts c;
  const double start = now();
  long k = 0;
  for (; k < inputs.count(); ++k) {
    if (o.maxTime > 0 && now() - start > o.maxTime) break;
    runOne(o, inputs.at(k), c);
    if (o.progress > 0 && (k + 1) % o.progress == 0)
      std::cerr << "fuzz: " << k + 1 << " inputs, " << c.findings << " findings, "
                << std::lround(now() - start) << " s\n";
  }
  const double seconds = std::max(1e-3, now() - start);
  std::cout << "fuzz: " << k << " inputs in " << seconds << " s ("
            << static_cast<double>(k) / seconds << " per s): refused " << c.refused << ", diverged "
            << c.diverged << ", ran " << c.ran << ", findings " << c.findings << "\n";
  return c.findings > 0 ? 1 : 0;
}
