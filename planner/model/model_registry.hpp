#pragma once
// Names -> motion models. The one place that lists the models; everything else (CLI, API,
// problem validation, the planners) asks here or asks the model itself, so adding a model is
// a new file plus one line in model_registry.cpp (or one register_model() call).
#include <functional>
#include <map>
#include <span>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/motion_model.hpp"

namespace bowc {

std::vector<std::string> model_names();
// The models a problem that names none is planned with (each that fits its map's dimension):
// ours, not the systems of other benchmarks, which their own problems name.
std::vector<std::string> default_model_names();

// Limit overrides by name, e.g. {"wheelbase": 0.5}.
using LimitOverrides = std::map<std::string, double>;

struct ModelEntry {
  std::string name;
  std::span<const LimitSpec> limits;
  std::function<std::unique_ptr<MotionModel>(const LimitOverrides&)> make;
  bool in_default_sets = true;  // see default_model_names()
};

// Adds a model under a new name until the returned handle is destroyed (a test's or an
// extension's own model; the built-in ones are listed in model_registry.cpp).
class ModelRegistration {
 public:
  explicit ModelRegistration(ModelEntry entry);
  ~ModelRegistration();
  ModelRegistration(const ModelRegistration&) = delete;
  ModelRegistration& operator=(const ModelRegistration&) = delete;

 private:
  std::string name_;
};

// Throws InputError(field, ...) for an unknown name, and InputError(<limits_field>.<limit>)
// for a limit the model does not have or one that is not positive.
std::unique_ptr<MotionModel> make_model(std::string_view name, const LimitOverrides& limits = {},
                                        const std::string& field = "model",
                                        const std::string& limits_field = "limits");

}  // namespace bowc
