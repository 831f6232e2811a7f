// Shared pieces of every force law: parameter declarations and AD-safe numerics.
// Units: SI throughout (m, N, Pa, rad). Stress in Pa, area in m^2, so stress * area = N.
#pragma once

#include <cmath>
#include <map>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "io/input_error.hpp"

namespace footbench {

// One named parameter of a law: its default, its unit, its plausible magnitude and its
// admissible range. The magnitude bounds |value|: beyond it a value is refused as implausible
// (a unit slip, 1e308), even where the law could evaluate it; it is declared for every parameter
// (tests/laws/registry_test.cpp checks that it is finite and holds the default).
struct ParamSpec {
  const char* name;
  double default_value;
  const char* unit;
  double magnitude;
  // Admissible range (inclusive unless the flags say open).
  double min = -HUGE_VAL;
  double max = HUGE_VAL;
  bool min_open = false;  // true: value must be > min (not >=)
};

// The magnitude of an angle parameter: two turns.
inline constexpr double kTwoTurns = 4 * 3.141592653589793;

// Parameter values of one law instance, in the order of the law's kParams.
using ParamValues = std::vector<double>;

// One text-valued parameter of a law (a table file, an extrapolation rule). Only table-based
// laws declare these (as kTextParams); default_value nullptr means the parameter is required.
struct TextParamSpec {
  const char* name;
  const char* default_value;  // nullptr: required
  const char* meaning;
};

// Text parameter values by name, e.g. {"table": "pf_table.csv"}.
using TextValues = std::map<std::string, std::string>;

// Shortest text that reads back as the same double ("0.1", "1e+06", "nan"), for messages.
std::string shortest_text(double v);

// Fill defaults, apply named overrides, check ranges. `where` is the file/key prefix for errors,
// e.g. file "models/x.toml", key "ligament[LongPlantar1_r].law_parameters".
ParamValues resolve_parameters(std::span<const ParamSpec> specs,
                               const std::map<std::string, double>& overrides,
                               const std::string& law_name, const std::string& file,
                               const std::string& key);

// Fill defaults of text parameters and reject unknown or missing ones (same message form as
// resolve_parameters). A law without text parameters passes an empty `specs`.
TextValues resolve_text_parameters(std::span<const TextParamSpec> specs, const TextValues& given,
                                   const std::string& law_name, const std::string& file,
                                   const std::string& key);

// AD-safe helpers. Comparisons look at the scalar part only, so a piecewise law differentiates
// as its active branch (ceres jet.h).
namespace ad {
using std::exp;
using std::log;
using std::sqrt;
using std::tanh;

// 1/2 (tanh(x) + 1): smooth step from 0 to 1.
template <typename T>
T smooth_step(const T& x) {
  return T(0.5) * (tanh(x) + T(1.0));
}

// sqrt(x^2 + eps^2): a length that is never sqrt(0) (Drake SafeSoftNorm).
template <typename T>
T soft_sqrt(const T& x2, double eps2 = 1e-24) {
  return sqrt(x2 + T(eps2));
}

// The plain value of a scalar: x itself for double, the scalar part for a ceres::Jet (also
// nested). For branch choice and messages only, never for arithmetic that must differentiate.
template <typename T>
double value(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return value(x.a);
  }
}

template <typename T>
T max0(const T& x) {
  return x > T(0.0) ? x : T(0.0);
}

// Horner's rule, coefficients highest power first.
template <typename T, std::size_t N>
T horner(const double (&c)[N], const T& x) {
  T acc = T(c[0]);
  for (std::size_t i = 1; i < N; ++i) acc = acc * x + T(c[i]);
  return acc;
}

// Taylor shift: the coefficients (highest power first) of p(x + 1) from those of p(lambda), so
// p can be evaluated by Horner's rule in x = lambda - 1. For the fitted polynomials with large
// alternating coefficients (Gefen 2002, Ker 1987) the cancellation then happens once, in these
// constants, instead of at every evaluation: the evaluation near lambda = 1 is smooth at the
// 1e-16 relative level (finite differences work), and p(1) is the rounded coefficient sum.
template <std::size_t N>
void shift_to_one(const double (&c)[N], double (&out)[N]) {
  for (std::size_t i = 0; i < N; ++i) out[i] = c[i];
  for (std::size_t k = 0; k + 1 < N; ++k)
    for (std::size_t j = 1; j < N - k; ++j) out[j] += out[j - 1];
}

// Horner's rule over a run of n coefficients, highest power first.
template <typename T>
T horner(const double* c, std::size_t n, const T& x) {
  T acc = T(c[0]);
  for (std::size_t i = 1; i < n; ++i) acc = acc * x + T(c[i]);
  return acc;
}
}  // namespace ad

}  // namespace footbench
