#pragma once
/// @file number_text.h
/// Strict parsing of one number field of a text input (the IMU and wheel-speed CSV readers), and numbers as
/// the texts of states and reasons show them.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rfgo {

/// `value` with `decimals` digits after the point ("1.5", not std::to_string's "1.500000").
inline std::string numberText(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

/// Parses the whole field (trailing blanks and a CR allowed) as a finite double; false for anything else (empty,
/// text, NaN, infinity, out of range).
inline bool parseFiniteNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  return errno == 0 && end && *end == '\0' && std::isfinite(*value);
}

}  // namespace rfgo
