#pragma once
// `--param NAME=VALUE` (repeatable), shared by plan and bench: VALUE is JSON where it parses
// as JSON (numbers, true/false), else a string.
#include <nlohmann/json.hpp>

#include "args.hpp"

namespace bowc::cli {

nlohmann::json param_flags(const Args& args);

}  // namespace bowc::cli
