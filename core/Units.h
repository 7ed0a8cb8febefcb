#pragma once
// Quantities with units, as written in input files: "6.25 kg", "20 km/h", "0.1 ms", "400 N".
// The reader converts once to SI (m, kg, s, N, Pa, rad); nothing inside legsim sees other units.
#include <array>
#include <string>
#include <string_view>

namespace legsim {

// Physical dimension as exponents of length, mass, time and plane angle. Angle is tracked as its
// own dimension so that a bare number is never taken for degrees or radians by accident.
struct Dimension {
  std::array<int, 4> exp{0, 0, 0, 0};  // L, M, T, angle
  bool operator==(const Dimension&) const = default;
  std::string describe() const;  // e.g. "force (N)"
};

namespace dim {
constexpr Dimension none{{0, 0, 0, 0}};
constexpr Dimension length{{1, 0, 0, 0}};
constexpr Dimension mass{{0, 1, 0, 0}};
constexpr Dimension time{{0, 0, 1, 0}};
constexpr Dimension angle{{0, 0, 0, 1}};
constexpr Dimension velocity{{1, 0, -1, 0}};
constexpr Dimension acceleration{{1, 0, -2, 0}};
constexpr Dimension angularVelocity{{0, 0, -1, 1}};
constexpr Dimension force{{1, 1, -2, 0}};
constexpr Dimension moment{{2, 1, -2, 0}};
constexpr Dimension stiffness{{0, 1, -2, 0}};      // N/m
constexpr Dimension damping{{0, 1, -1, 0}};        // N*s/m
constexpr Dimension rotStiffness{{2, 1, -2, -1}};  // N*m/rad
constexpr Dimension rotDamping{{2, 1, -1, -1}};    // N*m*s/rad
constexpr Dimension pressure{{-1, 1, -2, 0}};      // Pa
constexpr Dimension energy{{2, 1, -2, 0}};         // J
constexpr Dimension inertia{{2, 1, 0, 0}};         // kg*m^2
}  // namespace dim

// A unit expression parsed into its SI factor and dimension, e.g. "N*m/deg" -> (180/pi,
// rotStiffness).
struct Unit {
  double toSI = 1.0;
  Dimension dimension;
};

// Parses a unit expression made of known unit symbols joined by '*' and '/', with optional integer
// powers ("m/s^2"). Throws std::invalid_argument with the offending symbol.
Unit parseUnit(std::string_view text);

// Parses "<number> <unit>" and converts to SI, checking the dimension. Throws std::invalid_argument
// with a message naming what was expected, also for NaN, inf and a value that overflows in SI.
double parseQuantity(std::string_view text, const Dimension& expected);

// Returns `si` if it is finite; else throws std::invalid_argument naming the expected form. Every
// number read from input passes here, so no range check downstream ever sees NaN or inf.
double finiteQuantity(double si, const Dimension& expected);

// The unit symbols the parser knows, for error messages and docs.
std::string knownUnitSymbols();

}  // namespace legsim
