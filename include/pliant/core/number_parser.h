// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The one number parser of pliant, shared by the INI reader, the CSV readers and the command
/// line: strict and locale-independent (std::from_chars, so "0,5" is never one half whatever
/// LC_NUMERIC says).
///
/// Accepted: the whole text, no surrounding white space (callers trim), as
/// - a double: an optional sign ('+' or '-'), decimal digits with an optional '.', an optional
///   exponent ("1e-3", "-2.5E+2", ".5", "5."); "inf"/"infinity" (any case) only under
///   InfPolicy::kAllow; never NaN, never hexadecimal ("0x1p3"), never a value that overflows;
/// - an integer: an optional sign and decimal digits only ("007" is 7, not octal 7), within the
///   range of the target type (a '-' is rejected for unsigned types).
/// Rejected: empty text, white space, trailing junk ("1.5m", "1e"), a decimal comma ("0,5"),
/// two signs ("+-1").
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace pliant::core {

/// Whether a double may be infinite ("inf", "+inf", "-inf", "infinity"). NaN is always rejected.
enum class InfPolicy {
  kReject,  ///< Only finite values.
  kAllow,   ///< Infinities are accepted (e.g. a sensitivity meaning "never deform").
};

/// Why a text is not an accepted number.
enum class NumberStatus {
  kOk,          ///< Parsed.
  kSyntax,      ///< Not a number of the expected kind (empty, junk, hex, comma, ...).
  kOutOfRange,  ///< A number, but outside the range of the type (or overflowing a double).
  kNaN,         ///< "nan": never accepted.
  kInfinite,    ///< An infinity under InfPolicy::kReject.
};

/// A short description for messages: "expected a number", "number out of range", "NaN is not
/// allowed", "must be finite"; with `integer`, "expected an integer" / "integer out of range".
constexpr const char* Describe(NumberStatus status, bool integer = false) {
  switch (status) {
    case NumberStatus::kOk: return "ok";
    case NumberStatus::kSyntax: return integer ? "expected an integer" : "expected a number";
    case NumberStatus::kOutOfRange: return integer ? "integer out of range" : "number out of range";
    case NumberStatus::kNaN: return "NaN is not allowed";
    case NumberStatus::kInfinite: return "must be finite";
  }
  return "expected a number";
}

namespace internal {
// Drops one leading '+' (from_chars takes none) unless another sign follows it.
constexpr bool StripPlus(const char*& first, const char* last) {
  if (first != last && *first == '+') {
    ++first;
    if (first == last || *first == '-' || *first == '+') return false;
  }
  return first != last;
}
}  // namespace internal

/// Parses the whole `text` as a double (see the file comment); on kOk stores it in `*out`,
/// otherwise leaves `*out` unchanged.
inline NumberStatus ParseDouble(std::string_view text, double* out, InfPolicy inf = InfPolicy::kReject) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!internal::StripPlus(first, last)) return NumberStatus::kSyntax;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == last) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || ptr != last) return NumberStatus::kSyntax;
  if (std::isnan(v)) return NumberStatus::kNaN;
  if (std::isinf(v) && inf == InfPolicy::kReject) return NumberStatus::kInfinite;
  *out = v;
  return NumberStatus::kOk;
}

/// The whole `text` as a double, or std::nullopt for anything ParseDouble(text, &v, inf) rejects.
inline std::optional<double> ParseDouble(std::string_view text, InfPolicy inf = InfPolicy::kReject) {
  double v = 0.0;
  if (ParseDouble(text, &v, inf) != NumberStatus::kOk) return std::nullopt;
  return v;
}

/// Parses the whole `text` as a decimal integer of type Int (see the file comment); on kOk stores
/// it in `*out`, otherwise leaves `*out` unchanged. kOutOfRange when it does not fit Int.
template <typename Int>
NumberStatus ParseInteger(std::string_view text, Int* out) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "ParseInteger: Int must be an integer type");
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (!internal::StripPlus(first, last)) return NumberStatus::kSyntax;
  Int v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v, 10);
  if (ec == std::errc::result_out_of_range && ptr == last) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || ptr != last) return NumberStatus::kSyntax;
  *out = v;
  return NumberStatus::kOk;
}

/// The whole `text` as an Int, or std::nullopt for anything ParseInteger(text, &v) rejects.
template <typename Int>
std::optional<Int> ParseInteger(std::string_view text) {
  Int v = 0;
  if (ParseInteger(text, &v) != NumberStatus::kOk) return std::nullopt;
  return v;
}

}  // namespace pliant::core
