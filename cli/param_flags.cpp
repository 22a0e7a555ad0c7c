#include "param_flags.hpp"

namespace bowc::cli {

nlohmann::json param_flags(const Args& args) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& kv : args.values("--param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--param takes NAME=VALUE (got '" + kv + "')");
    try {
      params[kv.substr(0, eq)] = nlohmann::json::parse(kv.substr(eq + 1));
    } catch (const nlohmann::json::exception&) {
      params[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
  }
  return params;
}

}  // namespace bowc::cli
