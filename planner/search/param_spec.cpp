#include "search/param_spec.hpp"

#include <cmath>
#include <sstream>

#include "io/json_fields.hpp"
#include "util/input_error.hpp"

namespace bowc {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::map<std::string, double> read_params(const nlohmann::json& params, const std::vector<ParamSpec>& specs,
                                          const std::string& field) {
  std::map<std::string, double> out;
  if (params.is_null()) return out;
  if (!params.is_object()) throw InputError(field, field + " must be an object (got " + describe(params) + ")");
  for (const auto& spec : specs) {
    if (!params.contains(spec.name)) continue;
    const auto& v = params[spec.name];
    const std::string f = field + "." + spec.name;
    double x = 0.0;
    if (spec.type == "boolean") {
      if (!v.is_boolean()) throw InputError(f, f + " must be true or false (got " + describe(v) + ")");
      x = v.get<bool>() ? 1.0 : 0.0;
    } else {
      x = require_finite(v, f);
      if (spec.type == "integer" && x != std::floor(x))
        throw InputError(f, f + " must be an integer (got " + describe(v) + ")");
      if (x < spec.min || x > spec.max)
        throw InputError(f, f + " must be between " + num(spec.min) + " and " + num(spec.max) + " (got " + describe(v) + ")");
    }
    out[spec.name] = x;
  }
  return out;
}

nlohmann::json to_json(const std::vector<ParamSpec>& specs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& s : specs) {
    nlohmann::json d = s.type == "boolean" ? nlohmann::json(s.default_value != 0.0)
                       : s.type == "integer" ? nlohmann::json(static_cast<long>(s.default_value))
                                             : nlohmann::json(s.default_value);
    a.push_back({{"name", s.name}, {"type", s.type}, {"default", d}, {"min", s.min}, {"max", s.max},
                 {"description", s.description}});
  }
  return a;
}

}  // namespace bowc
