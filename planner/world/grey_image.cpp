#include "world/grey_image.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "util/input_error.hpp"
#include "world/grey_image_decoders.hpp"

namespace bowc {

GreyImage decode_grey_image(const std::vector<std::uint8_t>& bytes, const std::string& name,
                            const std::string& field, std::size_t max_pixels) {
  static const std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::equal(kPngSignature, kPngSignature + 8, bytes.begin()))
    return detail::decode_png_grey(bytes, name, field, max_pixels);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
    return detail::decode_pgm_grey(bytes, name, field, max_pixels);
  throw InputError(field, "map image '" + name + "' is neither a PNG nor a PGM (P2/P5) file");
}

GreyImage read_grey_image(const std::filesystem::path& path, const std::string& field,
                          std::size_t max_pixels) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(field, "map image '" + path.filename().string() + "' cannot be read (" +
                                path.string() + ")");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_grey_image(bytes, path.filename().string(), field, max_pixels);
}

}  // namespace bowc
