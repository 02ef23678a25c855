// Exact rationals for the model's inputs (docs/model.md §1): coordinates, finger parameters, travels.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>
#include <vector>

namespace regrasp {

/// An exact rational number (GMP). The model's inputs are rationals; doubles convert exactly.
using Rational = mpq_class;

/// The exact value of a finite double (every finite double is a dyadic rational).
Rational exact_rational(double value);

/// p/q in lowest terms (q ≠ 0). GMP's two-argument constructor does not reduce, and GMP's
/// operations require reduced operands: build quotients of integers through this.
inline Rational ratio(long p, long q) {
  Rational r(p, q);
  r.canonicalize();
  return r;
}

/// Parses "p/q", an integer, or a decimal with optional exponent ("-1.25", "3e-2") exactly.
/// Throws InputError naming `what` when the text is not such a number.
Rational parse_rational(std::string_view text, std::string_view what);

/// How many decimal digits parse_rational's value of `text` would hold: a fraction's digits on
/// both sides, a decimal's digits and its exponent's zeros ("1e-5000": 5001). Counts the digits
/// of any other text, which parse_rational refuses anyway. Cheap: a bound checked before the
/// value is built (docs/cli.md, "Input limits").
std::size_t decimal_size(std::string_view text);

/// The decimal digits of the least common multiple of the denominators of `values`, or a number
/// above `stop_above` as soon as it exceeds it (then cheap: the multiple only grows). A sum of
/// rationals — the vertex mean, say — has a denominator of that size: a polygon of 2,000 vertices
/// with distinct 4,000-digit denominators has a mean of 8·10^6 digits.
std::size_t common_denominator_digits(const std::vector<const Rational*>& values, std::size_t stop_above);

/// The double nearest to `q` (ties to even), as used by the double-precision backend.
double to_double(const Rational& q);

/// √q (q ≥ 0), correctly rounded to double: d_P and d_P / k are irrational in general.
double sqrt_to_double(const Rational& q);

/// The exact text for `q`: "p/q", or "p" when the denominator is 1.
std::string to_string(const Rational& q);

/// A text for messages: the exact text when it is short, else "≈" and six significant digits
/// (an exponent beyond the double range included).
std::string to_message_string(const Rational& q);

}  // namespace regrasp
