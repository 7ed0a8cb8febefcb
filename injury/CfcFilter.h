#pragma once
// The channel frequency class filter of SAE J211-1 (Appendix C) and ISO 6487: a 2-pole Butterworth
// low-pass run forward and then backward (4 poles, no phase shift), with
//   w_d = 2 pi CFC 2.0775,  w_a = tan(w_d T / 2),
// so that the response is flat at CFC and about -3 dB near 1.65 CFC. The ends are padded by point
// reflection about the first and last samples (10 ms or at least 10 samples) so that the filter
// starts and ends on the signal's own level and slope.
#include <vector>

namespace legsim {

// Filters samples taken at a constant rate (Hz). Throws std::invalid_argument when the rate is
// below ten times the class (J211's minimum sampling for a channel class).
std::vector<double> cfcFilter(const std::vector<double>& x, double sampleRate, double cfc);

}  // namespace legsim
