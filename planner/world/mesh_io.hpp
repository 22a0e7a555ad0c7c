#pragma once
// Triangle meshes from STL (ASCII or binary) and OBJ files, read the way the checker reads
// them (verify_traj.py load_mesh), plus the closedness check that the inside/outside parity
// test depends on.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "util/types.hpp"

namespace bowc {

using Triangle = std::array<Vec3, 3>;

// STL: ASCII when the file starts with "solid" and has "facet" in its first 1024 bytes
// (binary files often start with "solid" too), else binary. OBJ: "v" and "f" lines; faces
// are fan-triangulated, indices may be negative (relative) and carry /vt/vn parts.
// Throws InputError(field, ...) on anything malformed, on an empty mesh, and on a mesh that
// is not closed (some edge is shared by an odd number of triangles).
std::vector<Triangle> read_mesh(const std::filesystem::path& path, const std::string& field);

// The first edge of a triangle soup used by an odd number of triangles, welding vertices by
// exact coordinates; empty when every edge is used an even number of times.
std::string first_open_edge(const std::vector<Triangle>& tris);

}  // namespace bowc
