#include "regrasp/model/rational.hpp"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <cmath>
#include <mpfr.h>

#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

// Decimal exponents beyond this are refused: 10^100000 already has ~330000 bits, and a larger
// exponent is far more likely a typo than a coordinate.
constexpr long kMaxDecimalExponent = 100000;

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

[[noreturn]] void bad_number(std::string_view text, std::string_view what, std::string_view why) {
  throw InputError(std::string(what) + ": \"" + std::string(text) + "\" is not an exact number (" + std::string(why) +
                   "); write an integer, a decimal such as \"-1.25\" or a fraction \"p/q\"");
}

mpz_class pow10(unsigned long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, e);
  return p;
}

}  // namespace

Rational exact_rational(double value) {
  // mpq_set_d is exact for finite doubles, and its result is canonical: it strips the factors of
  // two the numerator shares with the power-of-two denominator (GMP 6.2, mpq/set_d.c), so no gcd
  // is needed (test Rational.ExactRationalIsCanonical holds it for every kind of double).
  return Rational(value);
}

Rational parse_rational(std::string_view text, std::string_view what) {
  std::string_view s = text;
  if (s.empty()) bad_number(text, what, "empty");
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view num = s.substr(0, slash), den = s.substr(slash + 1);
    std::string_view num_digits = (!num.empty() && (num[0] == '-' || num[0] == '+')) ? num.substr(1) : num;
    if (!all_digits(num_digits) || !all_digits(den))
      bad_number(text, what, "a fraction needs integers on both sides of '/'");
    mpz_class n(std::string(num_digits), 10), d(std::string(den), 10);
    if (d == 0) bad_number(text, what, "zero denominator");
    if (!num.empty() && num[0] == '-') n = -n;
    Rational q(n, d);
    q.canonicalize();
    return q;
  }
  bool negative = false;
  if (s[0] == '-' || s[0] == '+') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    std::string_view exp = s.substr(e + 1);
    bool exp_negative = false;
    if (!exp.empty() && (exp[0] == '-' || exp[0] == '+')) {
      exp_negative = exp[0] == '-';
      exp.remove_prefix(1);
    }
    if (!all_digits(exp)) bad_number(text, what, "malformed exponent");
    if (exp.size() > 7) bad_number(text, what, "exponent too large");
    exponent = std::stol(std::string(exp));
    if (exp_negative) exponent = -exponent;
    s = s.substr(0, e);
  }
  std::string_view int_part = s, frac_part;
  if (auto dot = s.find('.'); dot != std::string_view::npos) {
    int_part = s.substr(0, dot);
    frac_part = s.substr(dot + 1);
  }
  if (int_part.empty() && frac_part.empty()) bad_number(text, what, "no digits");
  if ((!int_part.empty() && !all_digits(int_part)) || (!frac_part.empty() && !all_digits(frac_part)))
    bad_number(text, what, "unexpected character");
  exponent -= static_cast<long>(frac_part.size());
  if (exponent > kMaxDecimalExponent || exponent < -kMaxDecimalExponent) bad_number(text, what, "exponent too large");
  mpz_class mantissa(std::string(int_part) + std::string(frac_part), 10);
  Rational q;
  if (exponent >= 0)
    q = Rational(mantissa * pow10(static_cast<unsigned long>(exponent)), 1);
  else
    q = Rational(mantissa, pow10(static_cast<unsigned long>(-exponent)));
  q.canonicalize();
  return negative ? Rational(-q) : q;
}

std::size_t decimal_size(std::string_view text) {
  std::size_t digits = 0;
  for (const char c : text) digits += c >= '0' && c <= '9';
  const std::size_t e = text.find_first_of("eE");
  if (text.find('/') != std::string_view::npos || e == std::string_view::npos) return digits;
  std::string_view exp = text.substr(e + 1);
  const bool negative = !exp.empty() && exp[0] == '-';
  if (!exp.empty() && (exp[0] == '-' || exp[0] == '+')) exp.remove_prefix(1);
  if (exp.empty() || exp.size() > 7 || !all_digits(exp)) return digits;
  const std::size_t exp_digits = exp.size();
  const long exponent = std::stol(std::string(exp));
  // The digits after a point shift the exponent down, as parse_rational reads it.
  const std::size_t dot = text.find('.');
  const long fraction = dot == std::string_view::npos || dot > e
                            ? 0
                            : static_cast<long>(std::count_if(text.begin() + static_cast<long>(dot) + 1,
                                                              text.begin() + static_cast<long>(e),
                                                              [](char c) { return c >= '0' && c <= '9'; }));
  const long shift = (negative ? -exponent : exponent) - fraction;
  return digits - exp_digits + static_cast<std::size_t>(shift < 0 ? -shift : shift);
}

std::size_t common_denominator_digits(const std::vector<const Rational*>& values, std::size_t stop_above) {
  mpz_class multiple(1);
  for (const Rational* q : values) {
    const mpz_class& d = q->get_den();
    if (mpz_divisible_p(multiple.get_mpz_t(), d.get_mpz_t())) continue;
    mpz_lcm(multiple.get_mpz_t(), multiple.get_mpz_t(), d.get_mpz_t());
    if (mpz_sizeinbase(multiple.get_mpz_t(), 10) > stop_above) break;
  }
  return mpz_sizeinbase(multiple.get_mpz_t(), 10);
}

double to_double(const Rational& q) {
  // Numerator and denominator exact as doubles: IEEE division rounds their quotient correctly.
  const std::size_t num_bits = mpz_sizeinbase(q.get_num_mpz_t(), 2), den_bits = mpz_sizeinbase(q.get_den_mpz_t(), 2);
  if (num_bits <= 53 && den_bits <= 53) return mpz_get_d(q.get_num_mpz_t()) / mpz_get_d(q.get_den_mpz_t());
  // A dyadic value (every double is one, and so are sums of them): the numerator exact as a
  // double, scaled by a power of two with one rounding (only where it falls below the normal range).
  if (num_bits <= 53 && mpz_popcount(q.get_den_mpz_t()) == 1)
    return std::ldexp(mpz_get_d(q.get_num_mpz_t()), -static_cast<int>(den_bits - 1));
  // Otherwise round through MPFR (mpq_get_d would truncate).
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

double sqrt_to_double(const Rational& q) {
  // Enclose √q between square roots of q rounded down and up, at rising precision, until both
  // ends round to the same double: rounding to nearest is monotone, so that double is the
  // nearest to √q. It ends: once the precision holds q exactly (or √q is irrational and the
  // enclosure narrows past the nearest midpoint) the two ends agree.
  for (mpfr_prec_t bits = 128;; bits *= 2) {
    mpfr_t lo, hi;
    mpfr_inits2(bits, lo, hi, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_q(lo, q.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(hi, q.get_mpq_t(), MPFR_RNDU);
    mpfr_sqrt(lo, lo, MPFR_RNDD);
    mpfr_sqrt(hi, hi, MPFR_RNDU);
    const double a = mpfr_get_d(lo, MPFR_RNDN), b = mpfr_get_d(hi, MPFR_RNDN);
    mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
    if (a == b || bits > (1 << 20)) return a;
  }
}

std::string to_string(const Rational& q) {
  // Numerator and denominator of one limb each (every double's value, every t a certificate
  // bisects to): their decimal digits by to_chars, as mpq_get_str writes them — an integer has
  // one decimal text — without GMP's general base conversion; larger ones by GMP.
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_size(num) > 1 || mpz_size(den) > 1) return q.get_str();
  char text[1 + 20 + 1 + 20];
  char* at = text;
  if (mpz_sgn(num) < 0) *at++ = '-';
  at = std::to_chars(at, std::end(text), static_cast<unsigned long long>(mpz_getlimbn(num, 0))).ptr;
  if (mpz_cmp_ui(den, 1) != 0) {
    *at++ = '/';
    at = std::to_chars(at, std::end(text), static_cast<unsigned long long>(mpz_getlimbn(den, 0))).ptr;
  }
  return std::string(text, at);
}

std::string to_message_string(const Rational& q) {
  std::string exact = q.get_str();
  if (exact.size() <= 32) return exact;
  mpfr_t x;
  mpfr_init2(x, 64);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  char buf[64];
  mpfr_snprintf(buf, sizeof buf, "%.6Rg", x);
  mpfr_clear(x);
  return std::string("≈") + buf;
}

}  // namespace regrasp
