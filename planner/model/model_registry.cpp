#include "model/model_registry.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>

#include "model/bicycle.hpp"
#include "model/quadrotor.hpp"
#include "model/unicycle.hpp"
#include "util/input_error.hpp"

namespace bowc {

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

// The built-in models, then any registered at run time.
std::vector<ModelEntry>& registry() {
  static std::vector<ModelEntry> e = {
      {"unicycle", Unicycle::specs(), [](const auto& o) { return std::make_unique<Unicycle>(o); }},
      {"bicycle", Bicycle::specs(), [](const auto& o) { return std::make_unique<Bicycle>(o); }},
      {"quadrotor", Quadrotor::specs(), [](const auto& o) { return std::make_unique<Quadrotor>(o); }},
  };
  return e;
}

std::vector<ModelEntry> entries() {
  std::lock_guard lock(registry_mutex());
  return registry();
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

std::unique_ptr<MotionModel> make_model(std::string_view name, const LimitOverrides& limits,
                                        const std::string& field, const std::string& limits_field) {
  for (const auto& e : entries()) {
    if (e.name != name) continue;
    for (const auto& [key, value] : limits) {
      const std::string f = limits_field + "." + key;
      bool known = false;
      std::vector<std::string> names;
      for (const auto& s : e.limits) {
        names.push_back(s.name);
        known = known || s.name == key;
      }
      if (!known)
        throw InputError(f, "unknown limit '" + key + "' for " + e.name + ": expected " + join_names(names));
      if (!std::isfinite(value)) throw InputError(f, f + " must be a finite number");
      if (value <= 0.0) throw InputError(f, f + " must be positive");
    }
    return e.make(limits);
  }
  throw InputError(field, "unknown model '" + std::string(name) + "': expected " +
                              join_names(model_names()));
}

ModelRegistration::ModelRegistration(ModelEntry entry) : name_(entry.name) {
  std::lock_guard lock(registry_mutex());
  for (const auto& e : registry())
    if (e.name == entry.name) throw std::invalid_argument("a model named '" + entry.name + "' is registered already");
  registry().push_back(std::move(entry));
}

ModelRegistration::~ModelRegistration() {
  std::lock_guard lock(registry_mutex());
  std::erase_if(registry(), [&](const ModelEntry& e) { return e.name == name_; });
}

}  // namespace bowc
