#pragma once
// Strict reading of map JSON fields. Every failure is an InputError naming the field
// ("map.obstacles[3].radius must be a positive number (got -1)"). The world layer keeps its
// own helpers rather than borrowing io's: io depends on world, not the other way round.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/types.hpp"

namespace bowc::map_fields {

std::string child(const std::string& parent, const std::string& key);  // "map" + "bounds"
std::string item(const std::string& parent, std::size_t i);            // "map.obstacles[2]"

// A short rendering of a value for messages: 3, "abc", an array, an object, NaN.
std::string show(const nlohmann::json& j);

const nlohmann::json& require(const nlohmann::json& object, const std::string& key,
                              const std::string& field);
double finite_number(const nlohmann::json& j, const std::string& field);
double positive_number(const nlohmann::json& j, const std::string& field);
std::string string_value(const nlohmann::json& j, const std::string& field);
// An array of exactly n finite numbers, into the first n components of a Vec3 (rest 0).
Vec3 point(const nlohmann::json& j, const std::string& field, int n);

}  // namespace bowc::map_fields
