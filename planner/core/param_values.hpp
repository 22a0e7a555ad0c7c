#pragma once
// Planner parameters as a user gave them (a problem's "params", a CLI --param, a REST body),
// before any planner has read them: a name, a number or a boolean, and the text the user
// wrote (for messages). Each planner's parameter table (plan/param_table.hpp) turns these
// into its own typed struct, once.
#include <map>
#include <string>

namespace bowc {

struct ParamValue {
  double number = 0.0;  // a boolean is 0 or 1
  bool boolean = false;  // given as true/false rather than as a number
  std::string text;     // as written, e.g. "2.5", "true"
};

using ParamValues = std::map<std::string, ParamValue>;

inline ParamValue param_number(double x, std::string text = "") {
  return {x, false, text.empty() ? std::to_string(x) : std::move(text)};
}
inline ParamValue param_flag(bool b) { return {b ? 1.0 : 0.0, true, b ? "true" : "false"}; }

}  // namespace bowc
