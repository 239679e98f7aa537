// Number formatting shared by the exporters: plain fixed-point text (no exponent,
// which Silhouette is reported to reject and which no format here needs).
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace tutrace::export_text {

// The shortest fixed-point text that reads back to exactly `value` ("40", "12.5");
// -0 is written "0" so mirrored coordinates do not show a sign.
inline std::string number(double value) {
  if (value == 0.0 || !std::isfinite(value)) return "0";
  char buffer[400];  // fixed notation of any finite double fits
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

// Exactly `decimals` digits after the point, as printf("%.*f") ("0.250000").
inline std::string fixed(double value, int decimals) {
  if (value == 0.0 || !std::isfinite(value)) value = 0.0;  // no "-0.000000"
  char buffer[400];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string text(buffer, result.ptr);
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

}  // namespace tutrace::export_text
