// The problem parser as the CLI reads a problem file (FORMATS.md): JSON text, then a problem
// whose map is inline or a file of maps/ (loaded once, then shared as the server shares them).
#include "fuzz_support.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static bowc::WorldCache cache;
  bowc::ProblemOptions options;
  options.max_inline_map_work = 1e6;  // an inline map past this is refused, keeping each input fast
  bowc::fuzz::refusing_is_fine([&] {
    const auto j = bowc::parse_json_text(bowc::fuzz::as_text(data, size), "problem.json");
    (void)bowc::parse_problem(j, bowc::fuzz::maps_dir(), options, cache);
  });
  return 0;
}
