#include "injury/Criteria.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/Math.h"
#include "injury/CfcFilter.h"

namespace legsim {

std::vector<double> tibiaIndex(const std::vector<double>& moment, const std::vector<double>& axial,
                               const TibiaIndexConstants& c) {
  std::vector<double> ti(moment.size());
  for (size_t i = 0; i < ti.size(); ++i)
    ti[i] = std::abs(moment[i] / c.criticalMoment) + std::abs(axial[i] / c.criticalForce);
  return ti;
}

double kthRiskAis2(double f) { return 1.0 / (1.0 + std::exp(5.7949 - 0.5196 * f)); }
double kthRiskAis3(double f) { return 1.0 / (1.0 + std::exp(4.9795 - 0.326 * f)); }

std::vector<std::string> criteriaChannels(const std::vector<std::string>& legs) {
  std::vector<std::string> out;
  for (const auto& leg : legs) {
    for (const char* section : {"tibia.upper", "tibia.lower", "femur.upper", "femur.lower"})
      for (const char* q : {".axial_force", ".bending_moment"}) out.push_back(leg + section + q);
    for (int k = 1; k <= kFemurSections; ++k)
      out.push_back(femurSection(leg, k) + ".bending_moment");
  }
  return out;
}

std::string femurSection(const std::string& leg, int k) {
  char name[24];
  std::snprintf(name, sizeof name, "femur.section_%02d", k);
  return leg + name;
}

namespace {

constexpr double kCfc = 600.0;  // SAE J211 / ISO 6487 class for femur and tibia loads

struct Signal {
  std::vector<double> v;
  bool ok = false;
};

// Samples per second of the kept histories (0 with fewer than three samples).
double sampleRate(const ChannelRecorder& rec) {
  const auto& t = rec.historyTimes();
  return t.size() < 3 ? 0.0 : (static_cast<double>(t.size()) - 1.0) / (t.back() - t.front());
}

// The CFC 600 filtered channels, each filtered once however many criteria and spans read it.
class FilteredSignals {
 public:
  explicit FilteredSignals(const ChannelRecorder& rec) : rec_(rec) {}
  const ChannelRecorder& recorder() const { return rec_; }
  const Signal& operator()(const std::string& name) {
    auto [it, added] = cache_.try_emplace(name);
    if (!added) return it->second;
    const auto& h = rec_.history(rec_.find(name));
    const double rate = sampleRate(rec_);
    if (h.size() == rec_.historyTimes().size() && rate >= 10.0 * kCfc)  // else: criteriaNote
      it->second = {cfcFilter(h, rate, kCfc), true};
    return it->second;
  }

 private:
  const ChannelRecorder& rec_;
  std::map<std::string, Signal> cache_;
};

// Largest value among the first n samples and its sample index.
std::pair<double, size_t> peakOf(const std::vector<double>& v, size_t n, bool smallest = false) {
  size_t k = 0;
  for (size_t i = 1; i < std::min(n, v.size()); ++i)
    if (smallest ? v[i] < v[k] : v[i] > v[k]) k = i;
  return {v[k], k};
}

// Resultant bending moment at each shaft section (CFC 600): its peak, and its value when the femur
// axial force (upper section, either sign) is largest; then the largest peak over the sections.
void femurBending(FilteredSignals& filtered, const std::string& leg,
                  const std::vector<double>& axial, size_t n, std::vector<Criterion>& out) {
  const ChannelRecorder& rec = filtered.recorder();
  const auto& t = rec.historyTimes();
  size_t kAxial = 0;
  for (size_t i = 1; i < std::min(n, axial.size()); ++i)
    if (std::abs(axial[i]) > std::abs(axial[kAxial])) kAxial = i;
  Criterion overall{leg + "femur.bending_moment_peak", -1.0, 0.0, "N*m", 0.0, ""};
  for (int k = 1; k <= kFemurSections; ++k) {
    std::string base = femurSection(leg, k);
    if (rec.find(base + ".bending_moment") < 0) return;
    const Signal& m = filtered(base + ".bending_moment");
    if (!m.ok) return;
    auto [peak, i] = peakOf(m.v, n);
    std::string where = "section " + std::to_string(k) + " of " + std::to_string(kFemurSections) +
                        " (upper cut 1 to lower cut " + std::to_string(kFemurSections) + ")";
    out.push_back({base + ".bending_moment_peak", peak, t[i], "N*m", 0.0,
                   "peak resultant femur bending moment at " + where +
                       ", rigid-mode section loads, CFC 600"});
    out.push_back({base + ".bending_moment_at_peak_axial", m.v[kAxial], t[kAxial], "N*m", 0.0,
                   "resultant femur bending moment at " + where +
                       " at the peak |femur axial force| (upper section), CFC 600 (Li 2021)"});
    if (peak > overall.value)
      overall.value = peak, overall.time = t[i],
      overall.source =
          "largest peak femur bending moment over the 16 shaft sections, at " + where + ", CFC 600";
  }
  out.push_back(overall);
}

}  // namespace

std::string criteriaNote(const ChannelRecorder& rec) {
  double rate = sampleRate(rec);
  if (rate == 0.0) return "no load-cell history was kept";
  if (rate >= 10.0 * kCfc) return "";
  char text[160];
  std::snprintf(text, sizeof text,
                "criteria not evaluated: CFC 600 needs at least 6000 samples per second, the time "
                "step gives %.0f",
                rate);
  return text;
}

namespace {

std::vector<Criterion> evaluate(FilteredSignals& filtered, const std::vector<std::string>& legs,
                                CriteriaSpan span) {
  const ChannelRecorder& rec = filtered.recorder();
  std::vector<Criterion> out;
  const auto& t = rec.historyTimes();
  const bool window = span == CriteriaSpan::Window;
  const size_t n = window ? rec.windowSamples() : t.size();
  for (const auto& leg : legs) {
    for (const char* section : {"tibia.upper", "tibia.lower"}) {
      std::string base = leg + section;
      const Signal &m = filtered(base + ".bending_moment"), &f = filtered(base + ".axial_force");
      if (!m.ok || !f.ok) continue;
      for (const auto& c : {kTibiaIndexRevised, kTibiaIndexMertz}) {
        auto [peak, k] = peakOf(tibiaIndex(m.v, f.v, c), n);
        out.push_back({base + ".tibia_index_" + c.label, peak, t[k], "1", 1.0,
                       std::string("Tibia Index, CFC 600; ") + c.source});
      }
    }
    // Beside the legform limits (compared, not equated: a legform's knee is not a knee).
    auto peakAbs = [&](const std::string& channel) -> std::pair<double, double> {
      int c = rec.find(channel);
      if (c < 0) return {-1.0, 0.0};
      const ChannelPeak& p = window ? rec.peak(c) : rec.runPeak(c);
      return std::abs(p.maxValue) >= std::abs(p.minValue)
                 ? std::make_pair(std::abs(p.maxValue), p.maxTime)
                 : std::make_pair(std::abs(p.minValue), p.minTime);
    };
    struct Limit {
      const char* channel;
      const char* name;
      const char* unit;
      double limit;
      const char* source;
    };
    const Limit limits[] = {
        {"knee.bending_angle", "knee.bending_angle_peak", "rad", 15.0 * kDeg,
         "peak |knee bending angle|; EEVC WG17 legform limit 15 deg"},
        {"knee.shear_displacement", "knee.shear_displacement_peak", "m", 0.006,
         "peak |knee shear displacement|; EEVC WG17 legform limit 6 mm"},
        {"MCL.max_elongation", "MCL.elongation_peak", "m", 0.022,
         "largest MCL fibre elongation from t = 0; Flex-PLI MCL limit 22 mm"},
        {"ACL.max_elongation", "ACL.elongation_peak", "m", 0.013,
         "largest ACL fibre elongation from t = 0; Flex-PLI ACL/PCL limit 13 mm"},
        {"PCL.max_elongation", "PCL.elongation_peak", "m", 0.013,
         "largest PCL fibre elongation from t = 0; Flex-PLI ACL/PCL limit 13 mm"},
    };
    for (const auto& l : limits) {
      auto [value, time] = peakAbs(leg + l.channel);
      if (value >= 0.0) out.push_back({leg + l.name, value, time, l.unit, l.limit, l.source});
    }
    // Bending at the load cells: the tibia against the Flex-PLI limit; the femur for sweeps and
    // reports, with no limit read against it.
    struct SectionPeak {
      const char* section;
      double limit;  // N*m, 0: none
      const char* source;
    };
    static const SectionPeak kSections[] = {
        {"tibia.upper", 340.0,
         "resultant tibia bending moment, CFC 600; Flex-PLI tibia limit 340 N*m"},
        {"tibia.lower", 340.0,
         "resultant tibia bending moment, CFC 600; Flex-PLI tibia limit 340 N*m"},
        {"femur.upper", 0.0, "resultant femur bending moment, CFC 600"},
        {"femur.lower", 0.0, "resultant femur bending moment, CFC 600"},
    };
    for (const SectionPeak& sp : kSections) {
      const Signal& m = filtered(leg + sp.section + ".bending_moment");
      if (!m.ok) continue;
      auto [peak, k] = peakOf(m.v, n);
      out.push_back(
          {leg + sp.section + ".bending_moment_peak", peak, t[k], "N*m", sp.limit, sp.source});
    }
    const Signal& femur = filtered(leg + "femur.upper.axial_force");
    if (femur.ok) femurBending(filtered, leg, femur.v, n, out);
    if (femur.ok) {
      auto [compression, k] = peakOf(femur.v, n, true);  // J211: compression is negative
      double kn = std::max(0.0, -compression) / 1000.0;
      out.push_back(
          {leg + "femur.upper.axial_compression", std::max(0.0, -compression), t[k], "N", 10000.0,
           "peak femur compression at the upper section, CFC 600; FMVSS 208 limit 10 kN"});
      out.push_back({leg + "femur.kth_risk_ais2", kthRiskAis2(kn), t[k], "1", 0.0,
                     "Kuppa 2001 knee-thigh-hip AIS2+ risk at the peak femur compression"});
      out.push_back({leg + "femur.kth_risk_ais3", kthRiskAis3(kn), t[k], "1", 0.0,
                     "Kuppa 2001 knee-thigh-hip AIS3+ risk at the peak femur compression"});
    }
  }
  return out;
}

}  // namespace

std::vector<Criterion> evaluateCriteria(const ChannelRecorder& rec,
                                        const std::vector<std::string>& legs, CriteriaSpan span) {
  FilteredSignals filtered(rec);
  return evaluate(filtered, legs, span);
}

RunCriteria evaluateRunCriteria(const ChannelRecorder& rec, const std::vector<std::string>& legs) {
  FilteredSignals filtered(rec);  // both spans read the same filtered signals
  return {evaluate(filtered, legs, CriteriaSpan::Window),
          evaluate(filtered, legs, CriteriaSpan::WholeRun)};
}

}  // namespace legsim
