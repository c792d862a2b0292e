// Unit parsing: the spec's examples, the ambiguity rules, cgs conversions used in magnetometry
// and surface science, error messages, and the si_unit() round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/units.hpp"

namespace {

using maic::Dimension;
using maic::parse_quantity;
using maic::parse_si;
using maic::parse_unit;
using maic::same_unit;
using maic::UnitError;
namespace dim = maic::dim;

constexpr double kPi = std::numbers::pi;

// Relative comparison: the expected values are independent physics, not copied output.
void expect_close(double actual, double expected, double rel = 1e-14) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << "expected " << expected;
}

void expect_quantity(const std::string& text, double value, Dimension d) {
  SCOPED_TRACE(text);
  const maic::Quantity q = parse_quantity(text);
  expect_close(q.value, value);
  EXPECT_EQ(q.dimension, d) << "got " << q.dimension.describe();
}

// The message of the UnitError that f throws, or a failure if it throws nothing.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const UnitError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UnitError thrown";
  return {};
}

std::string quantity_error(const std::string& text) {
  return error_of([&] { parse_quantity(text); });
}

std::string unit_error(const std::string& text) {
  return error_of([&] { parse_unit(text); });
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

const std::vector<Dimension>& all_named() {
  static const std::vector<Dimension> v = {dim::none,
                                           dim::length,
                                           dim::mass,
                                           dim::time,
                                           dim::current,
                                           dim::temperature,
                                           dim::amount,
                                           dim::luminous_intensity,
                                           dim::area,
                                           dim::volume,
                                           dim::inverse_length,
                                           dim::frequency,
                                           dim::velocity,
                                           dim::acceleration,
                                           dim::force,
                                           dim::energy,
                                           dim::power,
                                           dim::pressure,
                                           dim::surface_energy,
                                           dim::density,
                                           dim::number_density,
                                           dim::momentum,
                                           dim::moment_of_inertia,
                                           dim::torque,
                                           dim::magnetic_moment,
                                           dim::magnetic_flux_density,
                                           dim::current_per_length,
                                           dim::charge,
                                           dim::voltage,
                                           dim::dynamic_viscosity,
                                           dim::stiffness};
  return v;
}

TEST(UnitsSpec, ProductSpecExamples) {
  expect_quantity("100 nm", 1e-7, dim::length);
  expect_quantity("2.36 mm", 2.36e-3, dim::length);
  expect_quantity("5 A", 5.0, dim::current);
  expect_quantity("60 Hz", 60.0, dim::frequency);
  expect_quantity("0.26 emu", 2.6e-4, dim::magnetic_moment);
  expect_quantity("1.725e-21 J", 1.725e-21, dim::energy);
  expect_quantity("1.19 g/cm^3", 1190.0, dim::density);
  expect_quantity("35 mT", 0.035, dim::magnetic_flux_density);
  expect_quantity("73 GPa", 7.3e10, dim::pressure);
  expect_quantity("30 deg", kPi / 6, dim::none);
  expect_quantity("1 \u00c5", 1e-10, dim::length);
}

TEST(UnitsSpec, WrongDimensionMessageIsExact) {
  EXPECT_EQ(error_of([] { parse_si("5 A", dim::length); }),
            "expected a length, got '5 A' (a current)");
  EXPECT_EQ(error_of([] { parse_si("5 m", dim::none); }),
            "expected a dimensionless number, got '5 m' (a length)");
  EXPECT_EQ(error_of([] { parse_si("2 eV", dim::area); }),
            "expected an area, got '2 eV' (an energy)");
  EXPECT_EQ(error_of([] { parse_si("1 m^5", dim::length); }),
            "expected a length, got '1 m^5' (a quantity in m^5)");
}

TEST(UnitsSpec, ParseSiConverts) {
  expect_close(parse_si("100 nm", dim::length), 1e-7);
  expect_close(parse_si("5 A", dim::current), 5.0);
  expect_close(parse_si("50 %", dim::none), 0.5);
  // A bare number is already SI, whatever is expected.
  EXPECT_EQ(parse_si("2.5e-9", dim::length), 2.5e-9);
  EXPECT_EQ(parse_si("7", dim::magnetic_moment), 7.0);
  EXPECT_THROW(parse_si("3 furlong", dim::length), UnitError);
}

TEST(UnitsNumbers, NumberForms) {
  expect_quantity("-3", -3.0, dim::none);
  expect_quantity(".5", 0.5, dim::none);
  expect_quantity("1E3", 1000.0, dim::none);
  expect_quantity("+2 m", 2.0, dim::length);
  expect_quantity("-.25 s", -0.25, dim::time);
  expect_quantity("100nm", 1e-7, dim::length);
  expect_quantity("1e3m", 1000.0, dim::length);
  expect_quantity("  7 s \t", 7.0, dim::time);
  // The 'e' of eV must not be read as an exponent.
  expect_quantity("3eV", 3 * 1.602176634e-19, dim::energy);
  expect_quantity("4.5e-3 eV", 4.5e-3 * 1.602176634e-19, dim::energy);
}

TEST(UnitsNumbers, MalformedNumbers) {
  EXPECT_TRUE(contains(quantity_error("1.2.3 m"), "'1.2.3'"));
  EXPECT_TRUE(contains(quantity_error("1e5e3 m"), "'1e5e3'"));
  EXPECT_TRUE(contains(quantity_error("nm"), "'nm'"));
  EXPECT_TRUE(contains(quantity_error("5 m^"), "'^'"));
  EXPECT_THROW(parse_quantity(""), UnitError);
  EXPECT_THROW(parse_quantity("   "), UnitError);
  EXPECT_THROW(parse_quantity("."), UnitError);
  EXPECT_THROW(parse_quantity("-"), UnitError);
  EXPECT_THROW(parse_quantity("+-3"), UnitError);
  EXPECT_THROW(parse_quantity("inf"), UnitError);
  EXPECT_THROW(parse_quantity("nan m"), UnitError);
  EXPECT_THROW(parse_quantity("1e400 m"), UnitError);
  EXPECT_THROW(parse_quantity("5 10 m"), UnitError);
  EXPECT_THROW(parse_quantity("5 m^x"), UnitError);
}

TEST(UnitsErrors, UnknownUnitsAreNamed) {
  EXPECT_EQ(quantity_error("3 furlong"), "unknown unit 'furlong' in '3 furlong'");
  EXPECT_TRUE(contains(unit_error("furlong/s"), "'furlong'"));
  EXPECT_TRUE(contains(unit_error("kg m/parsec"), "'parsec'"));
  // Not units on purpose: oersted is an H field, "d" (day) clashes with deci, °C is affine.
  for (const char* bad :
       {"Oe", "d", "\u00b0C", "k", "kmin", "mh", "kdeg", "Kg", "KG", "NM", "MM", "m\u00b2"})
    EXPECT_THROW(parse_unit(bad), UnitError) << bad;
  // An error is also a maic::Error, so the command line catches it with the others.
  EXPECT_THROW(parse_unit("furlong"), maic::Error);
}

TEST(UnitsErrors, MalformedExpressions) {
  for (const char* bad :
       {"m/", "/s", "m*", "*m", "m//s", "W/(m K", "W/m K)", "m^2^3", "m -1", "A-turns/m", "m^100",
        "m^99 m^99", "m^1.5", "2 m", "kg/g/1000", "()", "((((((m))))))"})
    EXPECT_THROW(parse_unit(bad), UnitError) << bad;
}

TEST(UnitsParse, DimensionlessForms) {
  for (const char* u : {"", "  ", "1", "rad", "turns", "m/m", "1/1"}) {
    SCOPED_TRACE(u);
    const maic::Quantity q = parse_unit(u);
    EXPECT_EQ(q.value, 1.0);
    EXPECT_TRUE(q.dimension.dimensionless());
  }
  expect_close(parse_unit("%").value, 0.01);
  expect_close(parse_unit("deg").value, kPi / 180);
  expect_close(parse_unit("\u00b0").value, kPi / 180);
  expect_close(parse_quantity("180 deg").value, kPi);
  expect_close(parse_unit("mrad").value, 1e-3);
  expect_close(parse_unit("kg/g").value, 1000.0);
}

TEST(UnitsParse, AmbiguityRules) {
  expect_quantity("1 min", 60.0, dim::time);  // not milli-inch
  expect_quantity("1 h", 3600.0, dim::time);  // alone, h is the hour
  expect_quantity("1 hPa", 100.0, dim::pressure);
  expect_quantity("1 mm", 1e-3, dim::length);
  expect_quantity("1 Pa", 1.0, dim::pressure);  // not peta-year or anything prefixed
  expect_quantity("1 cd", 1.0, dim::luminous_intensity);
  expect_quantity("1 mol", 1.0, dim::amount);
  expect_quantity("1 ms", 1e-3, dim::time);
  expect_quantity("1 Ms", 1e6, dim::time);  // case matters
  expect_quantity("1 dyn", 1e-5, dim::force);
  expect_quantity("1 mT", 1e-3, dim::magnetic_flux_density);
  expect_quantity("1 mG", 1e-7, dim::magnetic_flux_density);
  expect_quantity("1 kG", 0.1, dim::magnetic_flux_density);
  expect_quantity("1 Gs", 1e-4, dim::magnetic_flux_density);  // gauss, not gigasecond
  expect_quantity("1 kA", 1e3, dim::current);
  expect_quantity("1 A", 1.0, dim::current);  // ampere, not angstrom
  expect_quantity("1 dam", 10.0, dim::length);
  expect_quantity("1 dg", 1e-4, dim::mass);
  expect_quantity("1 kg", 1.0, dim::mass);
  expect_quantity("1 meV", 1.602176634e-22, dim::energy);
  expect_quantity("1 memu", 1e-6, dim::magnetic_moment);
  expect_quantity("1 mbar", 100.0, dim::pressure);
}

TEST(UnitsParse, PrefixesAreExact) {
  const std::vector<std::pair<std::string, double>> cases = {
      {"ym", 1e-24}, {"zm", 1e-21}, {"am", 1e-18},     {"fm", 1e-15},     {"pm", 1e-12},
      {"nm", 1e-9},  {"um", 1e-6},  {"\u00b5m", 1e-6}, {"\u03bcm", 1e-6}, {"mm", 1e-3},
      {"cm", 1e-2},  {"dm", 1e-1},  {"dam", 1e1},      {"hm", 1e2},       {"km", 1e3},
      {"Mm", 1e6},   {"Gm", 1e9},   {"Tm", 1e12},      {"Pm", 1e15},      {"Em", 1e18}};
  for (const auto& [unit, value] : cases) {
    SCOPED_TRACE(unit);
    EXPECT_DOUBLE_EQ(parse_unit(unit).value, value);
    EXPECT_EQ(parse_unit(unit).dimension, dim::length);
  }
  // Small powers of ten are exact, not merely close.
  EXPECT_EQ(parse_unit("nm").value, 1e-9);
  EXPECT_EQ(parse_unit("g/cm^3").value, 1000.0);
  EXPECT_EQ(parse_unit("cm^3").value, 1e-6);
  EXPECT_EQ(parse_quantity("100 nm").value, 1e-7);
  EXPECT_NEAR(parse_unit("g/cm^3").value, 1000.0, 1000.0 * 1e-15);
}

TEST(UnitsParse, CompoundExpressionsAgree) {
  EXPECT_TRUE(same_unit("kg m s^-2", "N"));
  EXPECT_TRUE(same_unit("kg*m/s^2", "N"));
  EXPECT_TRUE(same_unit("kg\u00b7m\u00b7s^-2", "N"));
  EXPECT_TRUE(same_unit("kg m s-2", "N"));
  EXPECT_TRUE(same_unit("m s-1", "m/s"));
  EXPECT_TRUE(same_unit("J/m^2", "N/m"));
  EXPECT_TRUE(same_unit("kg/m/s^2", "Pa"));
  EXPECT_TRUE(same_unit("kg/m/s^2", "kg m^-1 s^-2"));
  EXPECT_TRUE(same_unit("kg/m s", "Pa s"));  // everything after '/' is the denominator
  EXPECT_TRUE(same_unit("W/(m K)", "W m^-1 K^-1"));
  EXPECT_TRUE(same_unit("W/(m*K)", "kg m s^-3 K^-1"));
  EXPECT_TRUE(same_unit("(m/s)^2", "m^2 s^-2"));
  EXPECT_TRUE(same_unit("Hz", "1/s"));
  EXPECT_TRUE(same_unit("Hz", "s^-1"));
  EXPECT_TRUE(same_unit("A turns/m", "A/m"));
  EXPECT_TRUE(same_unit("C", "A s"));
  EXPECT_TRUE(same_unit("V", "W/A"));
  EXPECT_TRUE(same_unit("ohm", "V/A"));
  EXPECT_TRUE(same_unit("\u03a9", "kg m^2 s^-3 A^-2"));
  EXPECT_TRUE(same_unit("\u2126", "ohm"));
  EXPECT_TRUE(same_unit("k\u03a9", "kohm"));
  EXPECT_TRUE(same_unit("Wb", "V s"));
  EXPECT_TRUE(same_unit("T", "Wb/m^2"));
  EXPECT_TRUE(same_unit("H", "Wb/A"));
  EXPECT_TRUE(same_unit("mL", "cm^3"));
  EXPECT_TRUE(same_unit("g/L", "kg/m^3"));
  EXPECT_TRUE(same_unit("\u212b", "angstrom"));
  expect_close(parse_unit("angstrom").value / parse_unit("nm").value, 0.1);
  EXPECT_FALSE(same_unit("N", "mN"));
  EXPECT_FALSE(same_unit("N", "J"));
  EXPECT_FALSE(same_unit("J/m^2", "J/m^3"));
  EXPECT_FALSE(same_unit("G", "T"));
}

TEST(UnitsParse, NonSiConversions) {
  // Reference values from the SI brochure and the cgs-Gaussian definitions.
  expect_close(parse_unit("eV").value, 1.602176634e-19);
  expect_close(parse_unit("erg").value, 1e-7);
  expect_close(parse_unit("atm").value, 101325.0);
  expect_close(parse_unit("bar").value, 1e5);
  expect_close(parse_unit("L").value, 1e-3);
  expect_close(parse_unit("G").value, 1e-4);
  expect_close(parse_unit("emu").value, 1e-3);
  expect_close(parse_unit("rpm").value, 2 * kPi / 60);
  expect_quantity("60 rpm", 2 * kPi, dim::frequency);
  expect_quantity("1 kW h", 3.6e6, dim::energy);
  expect_quantity("1 erg/s", 1e-7, dim::power);
  // Surface tension: 1 dyn/cm is 1 mN/m (water is about 72 dyn/cm).
  expect_quantity("72 dyn/cm", 0.072, dim::surface_energy);
  // Magnetisation: 1 emu/cm^3 is 1000 A/m.
  expect_quantity("1 emu/cm^3", 1000.0, dim::current_per_length);
  // Mass magnetisation: 1 emu/g is 1 A m^2/kg.
  expect_quantity("1 emu/g", 1.0, dim::magnetic_moment / dim::mass);
  expect_quantity("1 mPa s", 1e-3, dim::dynamic_viscosity);  // water at 20 C
  expect_quantity("1 mol/L", 1000.0, dim::amount / dim::volume);
  expect_close(parse_quantity("1 atm").value / parse_quantity("1 bar").value, 1.01325);
}

TEST(UnitsDimension, Arithmetic) {
  EXPECT_EQ(dim::force, dim::mass * dim::length / dim::time.pow(2));
  EXPECT_EQ(dim::energy / dim::time, dim::power);
  EXPECT_EQ(dim::pressure * dim::volume, dim::energy);
  EXPECT_EQ(dim::density * dim::volume, dim::mass);
  EXPECT_EQ(dim::voltage * dim::current, dim::power);
  EXPECT_EQ(dim::voltage * dim::charge, dim::energy);
  // The energy of a magnetic moment in a field, m.B, is an energy.
  EXPECT_EQ(dim::magnetic_moment * dim::magnetic_flux_density, dim::energy);
  EXPECT_EQ(dim::stiffness, dim::surface_energy);
  EXPECT_EQ(dim::torque, dim::energy);
  EXPECT_EQ(dim::time.pow(-1), dim::frequency);
  EXPECT_EQ(dim::length.pow(0), dim::none);
  EXPECT_TRUE(dim::none.dimensionless());
  EXPECT_TRUE((dim::length / dim::length).dimensionless());
  EXPECT_FALSE(dim::inverse_length.dimensionless());
  EXPECT_EQ(dim::pressure.exponents, (std::array<std::int8_t, 7>{-1, 1, -2, 0, 0, 0, 0}));
  EXPECT_EQ(parse_unit("T").dimension.exponents,
            (std::array<std::int8_t, 7>{0, 1, -2, -1, 0, 0, 0}));
}

TEST(UnitsDimension, Names) {
  const std::vector<std::pair<Dimension, std::string>> cases = {
      {dim::none, "dimensionless"},
      {dim::length, "length"},
      {dim::mass, "mass"},
      {dim::time, "time"},
      {dim::current, "current"},
      {dim::temperature, "temperature"},
      {dim::amount, "amount of substance"},
      {dim::luminous_intensity, "luminous intensity"},
      {dim::area, "area"},
      {dim::volume, "volume"},
      {dim::inverse_length, "inverse length"},
      {dim::frequency, "frequency"},
      {dim::velocity, "velocity"},
      {dim::acceleration, "acceleration"},
      {dim::force, "force"},
      {dim::energy, "energy"},
      {dim::torque, "energy"},
      {dim::power, "power"},
      {dim::pressure, "pressure"},
      {dim::density, "density"},
      {dim::number_density, "number density"},
      {dim::momentum, "momentum"},
      {dim::moment_of_inertia, "moment of inertia"},
      {dim::magnetic_moment, "magnetic moment"},
      {dim::magnetic_flux_density, "magnetic flux density"},
      {dim::current_per_length, "current per length"},
      {dim::charge, "charge"},
      {dim::voltage, "voltage"},
      {dim::dynamic_viscosity, "dynamic viscosity"}};
  for (const auto& [d, name] : cases) EXPECT_EQ(d.name(), name);
  // Surface energy and stiffness are the same dimension, so one name covers both.
  EXPECT_TRUE(contains(dim::surface_energy.name(), "surface energy"));
  EXPECT_TRUE(contains(dim::stiffness.name(), "stiffness"));
  EXPECT_EQ(dim::length.pow(5).name(), "");
  EXPECT_EQ((dim::mass / dim::length).name(), "");
}

TEST(UnitsDimension, Describe) {
  EXPECT_EQ(dim::length.describe(), "a length");
  EXPECT_EQ(dim::current.describe(), "a current");
  EXPECT_EQ(dim::energy.describe(), "an energy");
  EXPECT_EQ(dim::area.describe(), "an area");
  EXPECT_EQ(dim::acceleration.describe(), "an acceleration");
  EXPECT_EQ(dim::inverse_length.describe(), "an inverse length");
  EXPECT_EQ(dim::amount.describe(), "an amount of substance");
  EXPECT_EQ(dim::magnetic_moment.describe(), "a magnetic moment");
  EXPECT_EQ(dim::none.describe(), "a dimensionless number");
  EXPECT_EQ((dim::mass / dim::length).describe(), "a quantity in kg m^-1");
}

TEST(UnitsDimension, SiUnitStrings) {
  EXPECT_EQ(dim::none.si_unit(), "1");
  EXPECT_EQ(dim::length.si_unit(), "m");
  EXPECT_EQ(dim::mass.si_unit(), "kg");
  EXPECT_EQ(dim::frequency.si_unit(), "s^-1");
  EXPECT_EQ(dim::velocity.si_unit(), "m/s");
  EXPECT_EQ(dim::acceleration.si_unit(), "m/s^2");
  EXPECT_EQ(dim::density.si_unit(), "kg/m^3");
  EXPECT_EQ(dim::force.si_unit(), "N");
  EXPECT_EQ(dim::pressure.si_unit(), "Pa");
  EXPECT_EQ(dim::magnetic_moment.si_unit(), "A m^2");
  EXPECT_EQ(dim::magnetic_flux_density.si_unit(), "T");
  EXPECT_EQ(dim::dynamic_viscosity.si_unit(), "Pa s");
  EXPECT_EQ(dim::number_density.si_unit(), "m^-3");
  EXPECT_EQ(dim::length.pow(5).si_unit(), "m^5");
  EXPECT_EQ((dim::mass / (dim::length * dim::time.pow(3))).si_unit(), "kg m^-1 s^-3");
  EXPECT_EQ((dim::length / dim::mass).si_unit(), "m kg^-1");
  EXPECT_EQ((dim::mass / (dim::length * dim::temperature.pow(2))).si_unit(), "kg m^-1 K^-2");
}

void expect_round_trip(const Dimension& d) {
  const std::string unit = d.si_unit();
  SCOPED_TRACE(unit);
  ASSERT_FALSE(unit.empty());
  const maic::Quantity q = parse_unit(unit);
  EXPECT_EQ(q.value, 1.0);
  EXPECT_EQ(q.dimension, d);
}

TEST(UnitsDimension, SiUnitRoundTripsNamed) {
  for (const Dimension& d : all_named()) {
    EXPECT_FALSE(d.name().empty());
    expect_round_trip(d);
  }
}

TEST(UnitsDimension, SiUnitRoundTripsRandom) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> exponent(-4, 4);
  for (int trial = 0; trial < 500; ++trial) {
    Dimension d;
    for (auto& e : d.exponents) e = static_cast<std::int8_t>(exponent(rng));
    expect_round_trip(d);
  }
}

}  // namespace

// Found by tests/fuzz/fuzz_csv: "cPa63s" parsed to kg^63 m^-63 s^-125, whose SI unit (written by
// io.write_csv) did not parse again (exponents are at most 99); nested powers overflowed int.
// Every dimension a unit parses to is now one whose SI unit parses back to it.
TEST(UnitsSpec, ExponentsStayWithinWhatCanBeWrittenBack) {
  for (const char* bad :
       {"cPa63s", "m^50 m^50", "((((m^99)^99)^99)^99)^99", "(m^99)^99", "1/(s^60 s^60)"}) {
    EXPECT_THROW(maic::parse_unit(bad), maic::UnitError) << bad;
  }
  for (const char* good : {"Pa^33", "m^99", "s^-99", "kg m^2 s^-3 A^-1", "(m/s)^2", "mT", "emu"}) {
    const maic::Quantity q = maic::parse_unit(good);
    const maic::Quantity back = maic::parse_unit(q.dimension.si_unit());
    EXPECT_EQ(back.dimension, q.dimension) << good << " -> " << q.dimension.si_unit();
    EXPECT_EQ(back.value, 1.0) << good;
  }
}
