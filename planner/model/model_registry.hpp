#pragma once
// Names -> motion models. The one place that lists the models; everything else (CLI, API,
// problem validation) asks here, so adding a model is a new file plus one line below.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "model/motion_model.hpp"

namespace bowc {

std::vector<std::string> model_names();

// Throws InputError(field, ...) for an unknown name or an invalid limit. `limits` is the
// model's own object from a problem's "limits" (e.g. {"wheelbase": 0.5}) or null.
std::unique_ptr<MotionModel> make_model(std::string_view name, const nlohmann::json& limits,
                                        const std::string& field = "model",
                                        const std::string& limits_field = "limits");

std::unique_ptr<MotionModel> make_model(std::string_view name);

}  // namespace bowc
