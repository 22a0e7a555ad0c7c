#include "model/model_registry.hpp"

#include <cmath>
#include <functional>
#include <map>

#include <nlohmann/json.hpp>

#include "model/bicycle.hpp"
#include "model/quadrotor.hpp"
#include "model/unicycle.hpp"
#include "util/input_error.hpp"

namespace bowc {

namespace {

struct Entry {
  std::string name;
  std::span<const LimitSpec> specs;
  std::function<std::unique_ptr<MotionModel>(const std::map<std::string, double>&)> make;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {"unicycle", Unicycle::specs(), [](const auto& o) { return std::make_unique<Unicycle>(o); }},
      {"bicycle", Bicycle::specs(), [](const auto& o) { return std::make_unique<Bicycle>(o); }},
      {"quadrotor", Quadrotor::specs(), [](const auto& o) { return std::make_unique<Quadrotor>(o); }},
  };
  return e;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += (i + 1 == names.size()) ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> n;
  for (const auto& e : entries()) n.push_back(e.name);
  return n;
}

std::unique_ptr<MotionModel> make_model(std::string_view name, const nlohmann::json& limits,
                                        const std::string& field, const std::string& limits_field) {
  for (const auto& e : entries()) {
    if (e.name != name) continue;
    std::map<std::string, double> overrides;
    if (!limits.is_null()) {
      if (!limits.is_object())
        throw InputError(limits_field, limits_field + " must be an object of limit names to numbers");
      for (const auto& [key, value] : limits.items()) {
        const std::string f = limits_field + "." + key;
        bool known = false;
        std::vector<std::string> names;
        for (const auto& s : e.specs) {
          names.push_back(s.name);
          known = known || s.name == key;
        }
        if (!known)
          throw InputError(f, "unknown limit '" + key + "' for " + e.name + ": expected " +
                                  join_names(names));
        if (!value.is_number() || !std::isfinite(value.get<double>()))
          throw InputError(f, f + " must be a finite number");
        if (value.get<double>() <= 0.0) throw InputError(f, f + " must be positive");
        overrides[key] = value.get<double>();
      }
    }
    return e.make(overrides);
  }
  throw InputError(field, "unknown model '" + std::string(name) + "': expected " +
                              join_names(model_names()));
}

std::unique_ptr<MotionModel> make_model(std::string_view name) {
  return make_model(name, nlohmann::json());
}

}  // namespace bowc
