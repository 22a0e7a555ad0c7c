#include "world/occupancy_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "util/folder_name.hpp"
#include "util/input_error.hpp"
#include "world/grey_image.hpp"
#include "world/map_limits.hpp"
#include "world/occupancy_geometry.hpp"
#include "world/sdf_grid.hpp"

namespace bowc {
namespace {

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// Reading YAML values with messages that name the field and the file.
class YamlFields {
 public:
  YamlFields(const YAML::Node& root, std::string prefix, std::string file)
      : root_(root), prefix_(std::move(prefix)), file_(std::move(file)) {}

  std::string field(const std::string& key) const { return join(prefix_, key); }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(field(key), field(key) + " " + what + " (in " + file_ + ")");
  }

  YAML::Node get(const std::string& key, bool required) const {
    YAML::Node n = root_[key];
    if (required && (!n || n.IsNull())) fail(key, "is missing");
    return n;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
      fail(key, "must be a number (got " + describe(n) + ")");
    if (!std::isfinite(v)) fail(key, "must be a finite number (got " + n.Scalar() + ")");
    return v;
  }

  // A probability threshold in [0, 1], or the fallback when absent.
  double fraction(const std::string& key, double fallback) const {
    YAML::Node n = get(key, false);
    if (!n || n.IsNull()) return fallback;
    const double v = number(n, key);
    if (v < 0.0 || v > 1.0) fail(key, "must be between 0 and 1 (got " + n.Scalar() + ")");
    return v;
  }

  static std::string describe(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }

 private:
  YAML::Node root_;
  std::string prefix_, file_;
};

YAML::Node load_yaml(const std::filesystem::path& path, const std::string& prefix) {
  const std::string field = prefix.empty() ? "map" : prefix;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(field, "map file '" + path.string() + "' not found");
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(field, "map file '" + path.filename().string() + "' is not valid YAML: " + e.msg +
                                " (line " + std::to_string(e.mark.line + 1) + ", column " +
                                std::to_string(e.mark.column + 1) + ")");
  } catch (const YAML::Exception& e) {
    throw InputError(field, "map file '" + path.string() + "' cannot be read: " + e.msg);
  }
}

}  // namespace

OccupancyGrid load_occupancy_grid(const std::filesystem::path& yaml_path, const std::string& prefix) {
  const YAML::Node root = load_yaml(yaml_path, prefix);
  const std::string file = yaml_path.filename().string();
  if (!root.IsMap())
    throw InputError(prefix.empty() ? "map" : prefix,
                     "map file '" + file + "' must be a YAML mapping with image, resolution and origin");
  const YamlFields f(root, prefix, file);

  const YAML::Node image_node = f.get("image", true);
  if (!image_node.IsScalar() || image_node.Scalar().empty())
    f.fail("image", "must be the image's file name (got " + YamlFields::describe(image_node) + ")");
  const double resolution = f.number(f.get("resolution", true), "resolution");
  if (!(resolution > 0.0)) f.fail("resolution", "must be a positive number (got " + f.get("resolution", true).Scalar() + ")");

  const YAML::Node origin = f.get("origin", true);
  if (!origin.IsSequence() || (origin.size() != 2 && origin.size() != 3))
    f.fail("origin", "must be a list [x, y, yaw] (got " + YamlFields::describe(origin) + ")");
  double o[3] = {0, 0, 0};
  for (std::size_t i = 0; i < origin.size(); ++i)
    o[i] = f.number(origin[i], "origin[" + std::to_string(i) + "]");
  if (o[2] != 0.0)
    f.fail("origin[2]", "(yaw) must be 0: rotated occupancy maps are not supported");

  bool negate = false;
  if (YAML::Node n = f.get("negate", false); n && !n.IsNull()) {
    int iv = 0;
    bool bv = false;
    if (n.IsScalar() && YAML::convert<int>::decode(n, iv) && (iv == 0 || iv == 1)) negate = iv == 1;
    else if (n.IsScalar() && YAML::convert<bool>::decode(n, bv)) negate = bv;
    else f.fail("negate", "must be 0 or 1 (got " + YamlFields::describe(n) + ")");
  }
  const double occupied_thresh = f.fraction("occupied_thresh", 0.65);
  f.fraction("free_thresh", 0.196);
  if (YAML::Node n = f.get("mode", false); n && !n.IsNull()) {
    const std::string mode = n.IsScalar() ? n.Scalar() : "";
    if (mode == "raw")
      f.fail("mode", "'raw' is not supported: use trinary or scale (both mark a pixel occupied when "
                     "(255 - value) / 255 > occupied_thresh)");
    if (mode != "trinary" && mode != "scale")
      f.fail("mode", "must be trinary or scale (got " + YamlFields::describe(n) + ")");
  }

  const std::filesystem::path image_path = yaml_path.parent_path() / image_node.Scalar();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image_path, ec))
    throw InputError(f.field("image"), "map image '" + image_node.Scalar() + "' not found (looked in " +
                                           folder_name(image_path.parent_path()) + ")");
  const GreyImage img = read_grey_image(image_path, f.field("image"), kMaxGridCells);
  const std::size_t cells = static_cast<std::size_t>(img.width + 2) * (img.height + 2);
  if (cells > kMaxGridCells)
    throw InputError(f.field("image"), "map image '" + image_node.Scalar() + "' is too large: " +
                                           std::to_string(cells) + " cells with padding, more than " +
                                           std::to_string(kMaxGridCells));

  OccupancyGrid g;
  g.nx = img.width + 2;
  g.ny = img.height + 2;
  g.resolution = resolution;
  g.origin = Vec3(o[0] - resolution, o[1] - resolution, 0.0);
  g.occupied_cells.assign(cells, 1);
  std::size_t free_cells = 0;
  for (int r = 0; r < img.height; ++r) {
    const int j = img.height - r;  // image row 0 is the top
    for (int c = 0; c < img.width; ++c) {
      // The same double arithmetic as the checker, so borderline pixels agree.
      double p = (255.0 - img.pixels[static_cast<std::size_t>(r) * img.width + c]) / 255.0;
      if (negate) p = 1.0 - p;
      const bool occ = p > occupied_thresh;
      g.occupied_cells[static_cast<std::size_t>(j) * g.nx + (c + 1)] = occ ? 1 : 0;
      free_cells += occ ? 0 : 1;
    }
  }
  if (free_cells == 0)
    throw InputError(f.field("image"), "map image '" + image_node.Scalar() +
                                           "' has no free pixel (occupied_thresh " +
                                           std::to_string(occupied_thresh) + ", negate " +
                                           (negate ? "1" : "0") + "): check negate and the thresholds");
  return g;
}

World load_occupancy_world(const std::filesystem::path& yaml_path, const std::string& prefix) {
  OccupancyGrid g = load_occupancy_grid(yaml_path, prefix);
  auto sdf = std::make_unique<SdfGrid>(2, g.origin, g.resolution, g.nx, g.ny, 1);
  const std::vector<double> sd = occupancy_signed_distance(g, 0, 0, g.nx, g.ny);
  for (std::size_t i = 0; i < sd.size(); ++i) sdf->set(i, sd[i]);
  const Aabb extent = g.image_extent();
  std::vector<std::unique_ptr<ExactGeometry>> sources;
  sources.push_back(std::make_unique<OccupancyGeometry>(std::move(g)));
  return World(2, extent, std::move(sources), std::move(sdf), yaml_path.stem().string());
}

}  // namespace bowc
