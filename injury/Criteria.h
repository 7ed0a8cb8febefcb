#pragma once
// Injury criteria from the load-cell channels, filtered with CFC 600 as SAE J211 asks for femur and
// tibia loads: the Tibia Index at the upper and lower tibia sections, and femur axial force with
// the FMVSS 208 limit and Kuppa 2001's knee-thigh-hip risk. Rigid-mode load cells until the FE
// substructures give section loads.
#include <string>
#include <vector>

#include "core/Channels.h"

namespace legsim {

struct Criterion {
  std::string name;        // e.g. "right.tibia.upper.tibia_index_revised"
  double value = 0.0;      // peak (or, for risks, the risk at the peak load)
  double time = 0.0;       // s, of the peak
  std::string unit;        // "1", "N"
  double threshold = 0.0;  // the limit it is read against (0: none)
  std::string source;      // where the constants and the limit come from
};

// Tibia Index TI = |M_R / M_c| + |F_z / F_c| (Mertz 1993), M_R the resultant bending moment.
struct TibiaIndexConstants {
  double criticalMoment, criticalForce;  // N*m, N
  const char* label;
  const char* source;
};
constexpr TibiaIndexConstants kTibiaIndexRevised{240.0, 12000.0, "revised",
                                                 "revised TI, M_c 240 N*m, F_c 12 kN (Li 2021)"};
constexpr TibiaIndexConstants kTibiaIndexMertz{
    225.0, 35900.0, "mertz", "Mertz's 50th-percentile male values, M_c 225 N*m, F_c 35.9 kN"};

std::vector<double> tibiaIndex(const std::vector<double>& moment, const std::vector<double>& axial,
                               const TibiaIndexConstants& c);

// Kuppa 2001 knee-thigh-hip injury risk from the peak femur compression F (kN):
// P(AIS2+) = 1 / (1 + exp(5.7949 - 0.5196 F)), P(AIS3+) = 1 / (1 + exp(4.9795 - 0.326 F)).
double kthRiskAis2(double compressionKn);
double kthRiskAis3(double compressionKn);

// Sections along the femur shaft in rigid mode (injury/FemurSections.h) and their channel prefix,
// e.g. femurSection("right.", 3) = "right.femur.section_03".
constexpr int kFemurSections = 16;
std::string femurSection(const std::string& legPrefix, int k);

// The channels the criteria read, for ChannelRecorder::keepHistory.
std::vector<std::string> criteriaChannels(const std::vector<std::string>& legPrefixes);

// Why no criteria could be evaluated ("" when they could): no history, or a step too long for the
// CFC 600 filter (J211: at least ten samples per cycle of the class).
std::string criteriaNote(const ChannelRecorder& recorder);

// Over the evaluation window (core/EvaluationWindow.h; the signals are filtered whole, their
// peaks read inside the window), or over the whole run.
enum class CriteriaSpan { Window, WholeRun };

// Evaluates every criterion for the legs whose channels were kept (CFC 600 at the step rate).
std::vector<Criterion> evaluateCriteria(const ChannelRecorder& recorder,
                                        const std::vector<std::string>& legPrefixes,
                                        CriteriaSpan span = CriteriaSpan::Window);

// Both spans of a run, as summary.json reports them.
struct RunCriteria {
  std::vector<Criterion> window, wholeRun;
};
RunCriteria evaluateRunCriteria(const ChannelRecorder& recorder,
                                const std::vector<std::string>& legPrefixes);

}  // namespace legsim
