#pragma once
// A planner's tunables as a table (name, type, default, range, meaning). One table per
// planner drives validation, the CLI, `GET /api/planners` and the docs, so that what a
// user can set and what the code reads never drift apart.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

struct ParamSpec {
  std::string name;
  std::string type;  // "number", "integer", "boolean"
  double default_value;
  double min, max;
  std::string description;
};

// The values of the keys of `specs` present in `params` (booleans as 0/1), each checked for
// type and range. Unknown keys are ignored: FORMATS.md lets a planner skip others' keys. A
// known key of the wrong type or out of range is an InputError naming <field>.<key>.
std::map<std::string, double> read_params(const nlohmann::json& params, const std::vector<ParamSpec>& specs,
                                          const std::string& field = "params");

nlohmann::json to_json(const std::vector<ParamSpec>& specs);

}  // namespace bowc
