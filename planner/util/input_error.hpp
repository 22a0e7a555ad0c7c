#pragma once
// Every rejection of user input (problem files, maps, CLI flags, later HTTP bodies) is an
// InputError: a sentence a person can act on, plus the JSON path of the offending field
// so the server can report it as {"error": {"field": ...}}.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace bowc {

// A message fit to print: control characters a user sent (a NUL in a key, an escape code in a
// name) written as \u00XX. what() is a C string, so a NUL would cut the sentence short.
inline std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else {
      char b[7];
      std::snprintf(b, sizeof b, "\\u%04x", u);
      out += b;
    }
  }
  return out;
}

// `wrong_type`: the JSON has the wrong shape (a string where a number goes, NaN, a missing
// array); otherwise the value is well-formed but unacceptable (out of range, in collision).
// The server answers the first with 400 and the second with 422.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message, bool wrong_type = false)
      : std::runtime_error(printable(message)), field_(std::move(field)), wrong_type_(wrong_type) {}
  const std::string& field() const { return field_; }
  bool wrong_type() const { return wrong_type_; }

 private:
  std::string field_;
  bool wrong_type_;
};

}  // namespace bowc
