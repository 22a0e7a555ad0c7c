// The server's request parser, for POST /api/plan and POST /api/runs: every input must become
// a PlanJob or an ApiError with a 4xx status, never anything else.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "io/json_text.hpp"
#include "api_error.hpp"
#include "map_library.hpp"
#include "plan_request.hpp"

namespace {
const bowc::server::ServerConfig& config() {
  static const bowc::server::ServerConfig c = [] {
    bowc::server::ServerConfig c;
    c.maps_dir = bowc::fuzz::maps_dir().string();
    c.max_map_cells = 200'000;  // the server's caps, smaller: each input stays fast
    c.max_map_work = 1e6;
    return c;
  }();
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static bowc::server::MapLibrary maps(bowc::fuzz::maps_dir());
  const std::string body(bowc::fuzz::as_text(data, size));
  for (const bool run : {false, true}) {
    try {
      (void)bowc::server::parse_plan_request(body, config(), maps, run);
    } catch (const bowc::server::ApiError& e) {
      if (e.status < 400 || e.status >= 500) __builtin_trap();
      (void)bowc::dump_json(e.body());
    }
  }
  return 0;
}
