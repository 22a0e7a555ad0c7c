#include "model/model_registry.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>

#include "model/bicycle.hpp"
#include "model/car_trailer.hpp"
#include "model/quad2d.hpp"
#include "model/quadrotor.hpp"
#include "model/unicycle.hpp"
#include "model/unicycle1.hpp"
#include "model/unicycle2.hpp"
#include "util/input_error.hpp"
#include "util/name_list.hpp"

namespace bowc {

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

ModelEntry unicycle1(const char* name, double v_min, double v_max, double omega_min, double omega_max) {
  // The specs live as long as the registry (static storage per variant).
  static std::vector<std::unique_ptr<std::array<LimitSpec, 4>>> tables;
  tables.push_back(std::make_unique<std::array<LimitSpec, 4>>(Unicycle1::specs(v_min, v_max, omega_min, omega_max)));
  const std::array<LimitSpec, 4>& specs = *tables.back();
  return {name, specs, [name, &specs](const auto& o) { return std::make_unique<Unicycle1>(name, specs, o); }, false};
}

// The built-in models, then any registered at run time.
std::vector<ModelEntry>& registry() {
  static std::vector<ModelEntry> e = {
      {"unicycle", Unicycle::specs(), [](const auto& o) { return std::make_unique<Unicycle>(o); }},
      {"bicycle", Bicycle::specs(), [](const auto& o) { return std::make_unique<Bicycle>(o); }},
      {"quadrotor", Quadrotor::specs(), [](const auto& o) { return std::make_unique<Quadrotor>(o); }},
      // Dynobench's systems (docs/MODELS.md): the first-order unicycle's three variants are
      // one model with three sets of bounds.
      unicycle1("unicycle1_v0", -0.5, 0.5, -0.5, 0.5),
      unicycle1("unicycle1_v1", 0.25, 0.5, -0.5, 0.5),
      unicycle1("unicycle1_v2", 0.25, 0.5, -0.25, 0.5),
      {"unicycle2_v0", Unicycle2::specs(), [](const auto& o) { return std::make_unique<Unicycle2>(o); }, false},
      {"car1_v0", CarTrailer::specs(), [](const auto& o) { return std::make_unique<CarTrailer>(o); }, false},
      {"quad2d_v0", Quad2d::specs(), [](const auto& o) { return std::make_unique<Quad2d>(o); }, false},
  };
  return e;
}

std::vector<ModelEntry> entries() {
  std::lock_guard lock(registry_mutex());
  return registry();
}

}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> n;
  for (const auto& e : entries()) n.push_back(e.name);
  return n;
}

std::vector<std::string> default_model_names() {
  std::vector<std::string> n;
  for (const auto& e : entries())
    if (e.in_default_sets) n.push_back(e.name);
  return n;
}

std::unique_ptr<MotionModel> make_model(std::string_view name, const LimitOverrides& limits,
                                        const std::string& field, const std::string& limits_field) {
  for (const auto& e : entries()) {
    if (e.name != name) continue;
    for (const auto& [key, value] : limits) {
      const std::string f = limits_field + "." + key;
      const LimitSpec* spec = nullptr;
      std::vector<std::string> names;
      for (const auto& s : e.limits) {
        names.push_back(s.name);
        if (s.name == key) spec = &s;
      }
      if (!spec)
        throw InputError(f, "unknown limit '" + key + "' for " + e.name + ": expected " + name_list(names, " or "));
      if (!std::isfinite(value)) throw InputError(f, f + " must be a finite number");
      if (value <= 0.0 && !spec->signed_value) throw InputError(f, f + " must be positive");
    }
    try {
      return e.make(limits);
    } catch (const std::invalid_argument& bad) {  // limits that contradict each other (v_min above v_max)
      throw InputError(limits_field, bad.what());
    }
  }
  throw InputError(field, "unknown model '" + std::string(name) + "': expected " +
                              name_list(model_names(), " or "));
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
