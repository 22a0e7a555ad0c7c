// The inline occupancy layer (io/inline_occupancy.hpp): a grid it accepts must come back the
// same through occupancy_grid_to_json, since the studio edits maps that way round.
#include "fuzz_support.hpp"
#include "io/inline_occupancy.hpp"
#include "io/json_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bowc::fuzz::refusing_is_fine([&] {
    const auto j = bowc::parse_json_text(bowc::fuzz::as_text(data, size), "occupancy");
    const bowc::OccupancyGrid grid = bowc::occupancy_grid_from_json(j, "map.occupancy");
    const bowc::OccupancyGrid again = bowc::occupancy_grid_from_json(bowc::occupancy_grid_to_json(grid), "again");
    if (again.nx != grid.nx || again.ny != grid.ny || again.occupied_cells != grid.occupied_cells ||
        again.resolution != grid.resolution || again.origin != grid.origin)
      __builtin_trap();
  });
  return 0;
}
