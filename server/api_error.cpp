#include "api_error.hpp"

#include <iostream>
#include <new>

#include "io/json_text.hpp"
#include "util/input_error.hpp"

namespace bowc::server {

ApiError as_api_error(std::exception_ptr ep) {
  try {
    std::rethrow_exception(ep);
  } catch (const ApiError& e) {
    return e;
  } catch (const InputError& e) {
    return ApiError(e.wrong_type() ? 400 : 422, e.wrong_type() ? "bad_request" : "invalid_value", e.what(), e.field());
  } catch (const nlohmann::json::exception& e) {
    return ApiError(400, "bad_request", std::string("a value in the request has the wrong type: ") + e.what());
  } catch (const std::bad_alloc&) {
    return ApiError(503, "out_of_memory", "the server ran out of memory for this request; retry shortly", "", 5);
  } catch (const std::exception& e) {
    std::cerr << dump_json({{"event", "unexpected_error"}, {"what", e.what()}}) << std::endl;
    return ApiError(422, "unprocessable", std::string("the request could not be processed: ") + e.what());
  } catch (...) {
    std::cerr << dump_json({{"event", "unexpected_error"}}) << std::endl;
    return ApiError(422, "unprocessable", "the request could not be processed");
  }
}

}  // namespace bowc::server
