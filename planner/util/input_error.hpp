#pragma once
// Every rejection of user input (problem files, maps, CLI flags, later HTTP bodies) is an
// InputError: a sentence a person can act on, plus the JSON path of the offending field
// so the server can report it as {"error": {"field": ...}}.
#include <stdexcept>
#include <string>

#include "util/utf8.hpp"  // printable()

namespace bowc {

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
