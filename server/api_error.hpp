#pragma once
// The one error shape of the API: {"error": {"code", "message", "field"}} with an HTTP
// status chosen by what the client can do about it (see openapi.json).
#include <exception>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "util/utf8.hpp"  // printable()

namespace bowc::server {

struct ApiError : std::runtime_error {
  ApiError(int status, std::string code, std::string message, std::string field = "", int retry_after_s = 0)
      : std::runtime_error(printable(message)), status(status), code(std::move(code)), field(std::move(field)),
        retry_after_s(retry_after_s) {}
  int status;
  std::string code;
  std::string field;
  int retry_after_s;  // > 0: sent as Retry-After

  nlohmann::json body() const {
    nlohmann::json e = {{"code", code}, {"message", what()}};
    e["field"] = field.empty() ? nlohmann::json(nullptr) : nlohmann::json(field);
    return {{"error", e}};
  }
};

// What an exception that escaped a handler (or a planner process) means to the client.
// Validation throws ApiError or InputError; a JSON access of the wrong type that validation
// missed is still the request's shape (400); running out of memory is capacity (503); anything
// else is refused as this request's (422) and logged, so that no request earns a 500.
ApiError as_api_error(std::exception_ptr ep);

}  // namespace bowc::server
