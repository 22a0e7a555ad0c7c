#pragma once
// A planner's tunables as one table of {name, member, range, meaning}: it parses the user's
// values into the planner's typed struct (once, before planning), and describes them for the
// CLI, `GET /api/planners` and the docs, so that what a user can set and what the code reads
// never drift apart. The defaults are the struct's own initialisers.
//
//   const ParamTable<MyParams>& table() {
//     static const ParamTable<MyParams> t({
//         {"horizon_s", &MyParams::horizon_s, 0.1, 10.0, "how far ahead it looks (s)"},
//         {"restarts", &MyParams::restarts, 0, 100, "how often it starts over"},
//     });
//     return t;
//   }
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/param_values.hpp"
#include "util/input_error.hpp"

namespace bowc {

// What a table says of one parameter, for people and for the API.
// The model capabilities (model/motion_model.hpp's ModelCapabilities, by name) a parameter
// matters for, e.g. {"turns_in_place", false}; empty: every model. Clients show a parameter
// only for the models it affects.
using CapabilityCondition = std::vector<std::pair<std::string, bool>>;

struct ParamSpec {
  std::string name;
  std::string type;  // "number", "integer", "boolean"
  double default_value;
  double min, max;
  std::string description;
  CapabilityCondition applies_to;
};

template <class P>
struct ParamField {
  std::string name;
  std::variant<double P::*, int P::*, bool P::*> member;
  double min = 0.0, max = 1.0;  // ignored for booleans
  std::string description;
  const CapabilityCondition* applies_to = nullptr;  // a static one; null: every model
};

template <class P>
class ParamTable {
 public:
  explicit ParamTable(std::vector<ParamField<P>> fields) : fields_(std::move(fields)) {}

  // The values of this table's names in `values`, each checked for type and range, over the
  // defaults; names the table does not have are left to the caller (planners/, which knows
  // every planner's table). A value of the wrong type or out of range is an InputError
  // naming <field>.<name>.
  P parse(const ParamValues& values, const std::string& field = "params") const {
    P p;
    for (const auto& f : fields_) {
      const auto it = values.find(f.name);
      if (it == values.end()) continue;
      const ParamValue& v = it->second;
      const std::string name = field + "." + f.name;
      std::visit(
          [&](auto member) {
            using T = std::remove_reference_t<decltype(p.*member)>;
            if constexpr (std::is_same_v<T, bool>) {
              if (!v.boolean) throw InputError(name, name + " must be true or false (got " + v.text + ")", true);
              p.*member = v.number != 0.0;
            } else {
              if (v.boolean) throw InputError(name, name + " must be a finite number (got " + v.text + ")", true);
              if (std::is_same_v<T, int> && v.number != std::floor(v.number))
                throw InputError(name, name + " must be an integer (got " + v.text + ")");
              if (v.number < f.min || v.number > f.max)
                throw InputError(name, name + " must be between " + text(f.min) + " and " + text(f.max) + " (got " + v.text + ")");
              p.*member = static_cast<T>(v.number);
            }
          },
          f.member);
    }
    return p;
  }

  std::vector<ParamSpec> specs() const {
    static const P d{};  // static: GCC 12 sees an uninitialised read through the member pointers otherwise
    std::vector<ParamSpec> out;
    for (const auto& f : fields_)
      std::visit(
          [&](auto member) {
            using T = std::remove_cvref_t<decltype(d.*member)>;
            const char* type = std::is_same_v<T, bool> ? "boolean" : std::is_same_v<T, int> ? "integer" : "number";
            const bool flag = std::is_same_v<T, bool>;
            out.push_back({f.name, type, static_cast<double>(d.*member), flag ? 0.0 : f.min, flag ? 1.0 : f.max, f.description,
                           f.applies_to ? *f.applies_to : CapabilityCondition{}});
          },
          f.member);
    return out;
  }

 private:
  static std::string text(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }
  std::vector<ParamField<P>> fields_;
};

}  // namespace bowc
