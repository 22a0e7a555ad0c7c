#pragma once
// Every rejection of user input (problem files, maps, CLI flags, later HTTP bodies) is an
// InputError: a sentence a person can act on, plus the JSON path of the offending field
// so the server can report it as {"error": {"field": ...}}.
#include <stdexcept>
#include <string>

namespace bowc {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace bowc
