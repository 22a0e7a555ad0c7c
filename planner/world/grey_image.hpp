#pragma once
// Decoding the image of a ROS occupancy map into 8-bit grey, exactly as PIL's
// Image.convert("L") does, because the independent checker (verify_traj.py) reads maps that
// way and the planner must see the same obstacles:
//   - colour: L = (19595 R + 38470 G + 7471 B + 32768) >> 16 (ITU-R 601 luma, PIL's rounding);
//   - palette: looked up, then as colour; alpha and tRNS are ignored (no compositing);
//   - 1/2/4-bit grey: scaled to 0..255;
//   - 16-bit samples: the high byte, except 16-bit grey without alpha, which PIL opens as
//     32-bit integers and then *clips* to 255 (a PIL quirk we reproduce on purpose);
//   - PGM (P2 ascii / P5 binary): maxval < 256 scaled to 255 with rounding; maxval > 255
//     clipped like 16-bit grey PNG.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bowc {

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, row 0 at the top, as stored in the file
};

// Reads a PNG or PGM file (told apart by its signature, not its name). Throws InputError
// with `field` on any problem; refuses images with more than max_pixels pixels before
// decoding them.
GreyImage read_grey_image(const std::filesystem::path& path, const std::string& field,
                          std::size_t max_pixels);

// The same from bytes already in memory; `name` is used in messages.
GreyImage decode_grey_image(const std::vector<std::uint8_t>& bytes, const std::string& name,
                            const std::string& field, std::size_t max_pixels);

}  // namespace bowc
