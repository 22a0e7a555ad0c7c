#pragma once
// Typed field access with messages that name the field and say what to do.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

// "start[2] must be a finite number (got NaN)" and friends. Throw InputError.
double require_finite(const nlohmann::json& j, const std::string& field);
double require_positive(const nlohmann::json& j, const std::string& field);
std::vector<double> require_finite_array(const nlohmann::json& j, const std::string& field,
                                         std::size_t size);
std::string require_string(const nlohmann::json& j, const std::string& field);
std::uint64_t require_seed(const nlohmann::json& j, const std::string& field);

// A short rendering of a JSON value for messages ("\"abc\"", "[1,2]", "an object").
std::string describe(const nlohmann::json& j);

}  // namespace bowc
