// Physical dimensions and unit strings. Everything that crosses a port is SI; this is the one
// place that turns "100 nm" or "1.19 g/cm^3" into SI numbers and checks their dimension.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace maic {

// Exponents of the SI base units, in the order m, kg, s, A, K, mol, cd.
struct Dimension {
  std::array<std::int8_t, 7> exponents{};

  constexpr bool operator==(const Dimension&) const = default;
  constexpr Dimension operator*(const Dimension& o) const {
    Dimension d;
    for (std::size_t i = 0; i < 7; ++i) d.exponents[i] = exponents[i] + o.exponents[i];
    return d;
  }
  constexpr Dimension operator/(const Dimension& o) const {
    Dimension d;
    for (std::size_t i = 0; i < 7; ++i) d.exponents[i] = exponents[i] - o.exponents[i];
    return d;
  }
  constexpr Dimension pow(int n) const {
    Dimension d;
    for (std::size_t i = 0; i < 7; ++i) d.exponents[i] = static_cast<std::int8_t>(exponents[i] * n);
    return d;
  }
  constexpr bool dimensionless() const { return *this == Dimension{}; }

  // A human name with its article for messages: "a length", "a magnetic moment", or, for an
  // unnamed combination, "a quantity in kg m^-1 s^-2".
  std::string describe() const;
  // The plain name ("length") or empty if the combination has none.
  std::string name() const;
  // The canonical SI unit string: "m", "kg m^-3", "m s^-1", "1" for dimensionless.
  std::string si_unit() const;
};

namespace dim {
constexpr Dimension base(int i) {
  Dimension d;
  d.exponents[static_cast<std::size_t>(i)] = 1;
  return d;
}
inline constexpr Dimension none{};
inline constexpr Dimension length = base(0);
inline constexpr Dimension mass = base(1);
inline constexpr Dimension time = base(2);
inline constexpr Dimension current = base(3);
inline constexpr Dimension temperature = base(4);
inline constexpr Dimension amount = base(5);
inline constexpr Dimension luminous_intensity = base(6);
inline constexpr Dimension area = length.pow(2);
inline constexpr Dimension volume = length.pow(3);
inline constexpr Dimension inverse_length = none / length;
inline constexpr Dimension frequency = none / time;  // also angular velocity (rad/s)
inline constexpr Dimension velocity = length / time;
inline constexpr Dimension acceleration = velocity / time;
inline constexpr Dimension force = mass * acceleration;
inline constexpr Dimension energy = force * length;
inline constexpr Dimension power = energy / time;
inline constexpr Dimension pressure = force / area;         // also stress, modulus
inline constexpr Dimension surface_energy = energy / area;  // also work of adhesion, N/m
inline constexpr Dimension density = mass / volume;
inline constexpr Dimension number_density = none / volume;
inline constexpr Dimension momentum = mass * velocity;
inline constexpr Dimension moment_of_inertia = mass * area;
inline constexpr Dimension torque = energy;
inline constexpr Dimension magnetic_moment = current * area;  // A m^2 (1 emu = 1e-3 A m^2)
inline constexpr Dimension magnetic_flux_density = mass / (time.pow(2) * current);  // T
inline constexpr Dimension current_per_length = current / length;  // A/m, also turns x A per m
inline constexpr Dimension charge = current * time;
inline constexpr Dimension voltage = power / current;
inline constexpr Dimension dynamic_viscosity = pressure * time;
inline constexpr Dimension stiffness = force / length;  // N/m, a spring constant
}  // namespace dim

// A dimension with the word and the unit people use for it, for declarations and their help
// text: a Dimension alone cannot tell a stiffness (N/m) from a surface energy (J/m^2), nor a
// frequency (Hz) from an angular velocity (rad/s), nor an angle (rad) from a plain number.
// Values stay SI; only what `maic plugins show` prints differs.
struct QuantityKind {
  Dimension dimension;
  std::string_view name;
  std::string_view unit;
  constexpr operator Dimension() const { return dimension; }  // NOLINT: a kind is its dimension
};

namespace kind {
inline constexpr QuantityKind stiffness{dim::stiffness, "stiffness", "N/m"};
inline constexpr QuantityKind surface_energy{dim::surface_energy, "surface energy", "J/m^2"};
inline constexpr QuantityKind frequency{dim::frequency, "frequency", "Hz"};
inline constexpr QuantityKind angular_velocity{dim::frequency, "angular velocity", "rad/s"};
inline constexpr QuantityKind angle{dim::none, "angle", "rad"};
inline constexpr QuantityKind modulus{dim::pressure, "modulus", "Pa"};
}  // namespace kind

// A number with its dimension, in SI.
struct Quantity {
  double value = 0.0;
  Dimension dimension{};
};

// The one number syntax of workflows and data files (YAML values, CSV cells, particle and
// field-map files): an optional sign, then a decimal number that starts with a digit or a point
// ("1", "-2.5e-3", ".5"), the whole text, finite. Not "inf", "nan", "0x10", "1e400" (out of
// range), "1 2" or a text with a NUL byte. Gives false and leaves `out` alone otherwise;
// `out_of_range` (when given) says whether the text was a number too large for a double.
bool parse_decimal(std::string_view text, double& out, bool* out_of_range = nullptr);

// Parses a unit expression into its SI factor and dimension: "nm" -> {1e-9, length},
// "g/cm^3" -> {1000, density}, "m s^-1", "kg*m/s^2", "emu", "1" or "" (dimensionless).
// Throws UnitError naming the part it does not know.
Quantity parse_unit(std::string_view unit);

// Parses "<number> [unit]" ("100 nm", "1.725e-21 J", "35 mT", "0.5"). A bare number is SI and
// dimensionless. Throws UnitError.
Quantity parse_quantity(std::string_view text);

// Parses text and converts it to SI, requiring the given dimension. A bare number is taken as
// already SI, whatever the dimension. Throws UnitError "expected a length, got '5 A' (a current)".
double parse_si(std::string_view text, Dimension expected);

// True when two unit strings have the same dimension and the same SI factor ("N" and
// "kg m s^-2"; not "N" and "mN").
bool same_unit(std::string_view a, std::string_view b);

}  // namespace maic
