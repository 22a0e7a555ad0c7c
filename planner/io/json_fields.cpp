#include "io/json_fields.hpp"

#include <cmath>

#include "io/json_text.hpp"
#include "util/input_error.hpp"
#include "util/utf8.hpp"

namespace bowc {

std::string describe(const nlohmann::json& j) {
  if (auto nf = nonfinite_literal(j); !nf.empty()) return nf;
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  return clip_utf8(dump_json(j));
}

double require_finite(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw InputError(field, field + " must be a finite number (got " + describe(j) + ")", true);
  return j.get<double>();
}

double require_positive(const nlohmann::json& j, const std::string& field) {
  const double v = require_finite(j, field);
  if (v <= 0.0) throw InputError(field, field + " must be positive (got " + describe(j) + ")");
  return v;
}

std::vector<double> require_finite_array(const nlohmann::json& j, const std::string& field,
                                         std::size_t size) {
  if (!j.is_array() || j.size() != size)
    throw InputError(field, field + " must be an array of " + std::to_string(size) +
                                " numbers (got " + describe(j) + ")", true);
  std::vector<double> out;
  for (std::size_t i = 0; i < size; ++i)
    out.push_back(require_finite(j[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

std::string require_string(const nlohmann::json& j, const std::string& field) {
  if (!j.is_string() || !nonfinite_literal(j).empty())
    throw InputError(field, field + " must be a string (got " + describe(j) + ")", true);
  return j.get<std::string>();
}

std::uint64_t require_seed(const nlohmann::json& j, const std::string& field) {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return j.get<std::uint64_t>();
  throw InputError(field, field + " must be a non-negative integer (got " + describe(j) + ")", true);
}

}  // namespace bowc
