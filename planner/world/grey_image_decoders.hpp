#pragma once
// The two decoders behind read_grey_image (grey_image.hpp), one file each.
#include <cstdint>
#include <string>
#include <vector>

#include "world/grey_image.hpp"

namespace bowc::detail {

GreyImage decode_png_grey(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& field, std::size_t max_pixels);
GreyImage decode_pgm_grey(const std::vector<std::uint8_t>& bytes, const std::string& name,
                          const std::string& field, std::size_t max_pixels);

}  // namespace bowc::detail
