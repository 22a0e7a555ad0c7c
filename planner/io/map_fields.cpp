#include "io/map_fields.hpp"

#include <cmath>

#include "util/input_error.hpp"
#include "util/utf8.hpp"

namespace bowc::map_fields {

std::string child(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string item(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string show(const nlohmann::json& j) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  }
  if (j.is_array()) return j.size() <= 4 ? j.dump() : "an array of " + std::to_string(j.size());
  if (j.is_object()) return "an object";
  if (j.is_null()) return "null";
  return clip_utf8(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

const nlohmann::json& require(const nlohmann::json& object, const std::string& key,
                              const std::string& field) {
  auto it = object.find(key);
  if (it == object.end()) throw InputError(field, field + " is missing");
  return *it;
}

double finite_number(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number()) throw InputError(field, field + " must be a finite number (got " + show(j) + ")");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(field, field + " must be a finite number (got " + show(j) + ")");
  return v;
}

double positive_number(const nlohmann::json& j, const std::string& field) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) || !(j.get<double>() > 0.0))
    throw InputError(field, field + " must be a positive number (got " + show(j) + ")");
  return j.get<double>();
}

std::string string_value(const nlohmann::json& j, const std::string& field) {
  if (!j.is_string() || j.get<std::string>().empty())
    throw InputError(field, field + " must be a non-empty string (got " + show(j) + ")");
  return j.get<std::string>();
}

Vec3 point(const nlohmann::json& j, const std::string& field, int n) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(n))
    throw InputError(field, field + " must be an array of " + std::to_string(n) + " numbers (got " +
                                show(j) + ")");
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < n; ++i) v[i] = finite_number(j[i], item(field, i));
  return v;
}

}  // namespace bowc::map_fields
