#include "world/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string_view>

#include "util/input_error.hpp"

namespace bowc {
namespace {

class MeshParser {
 public:
  MeshParser(std::string name, std::string field) : name_(std::move(name)), field_(std::move(field)) {}

  [[noreturn]] void fail(const std::string& what, std::size_t line = 0) const {
    std::string where = line ? " line " + std::to_string(line) + ":" : "";
    throw InputError(field_, field_ + ": mesh '" + name_ + "'" + where + " " + what);
  }

  // Appending in steps: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(view).
  static std::string quoted(std::string_view tok) {
    std::string s(1, '\'');
    s.append(tok);
    s.push_back('\'');
    return s;
  }

  static std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const std::size_t s = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i > s) out.push_back(line.substr(s, i - s));
    }
    return out;
  }

  double number(std::string_view tok, std::size_t line) const {
    double v = 0;
    const char* b = tok.data();
    if (!tok.empty() && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, tok.data() + tok.size(), v);
    if (ec != std::errc() || ptr != tok.data() + tok.size() || !std::isfinite(v))
      fail(quoted(tok) + " is not a finite number", line);
    return v;
  }

  template <typename F>
  static void each_line(const std::string& text, F&& f) {
    std::size_t line = 0, pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      f(std::string_view(text).substr(pos, end - pos), ++line);
      pos = end + 1;
    }
  }

  std::vector<Triangle> ascii_stl(const std::string& text) const {
    std::vector<Vec3> v;
    each_line(text, [&](std::string_view line, std::size_t n) {
      auto t = tokens(line);
      if (t.empty() || t[0] != "vertex") return;
      if (t.size() < 4) fail("a vertex needs three coordinates", n);
      v.emplace_back(number(t[1], n), number(t[2], n), number(t[3], n));
    });
    if (v.size() % 3 != 0) fail("has " + std::to_string(v.size()) + " vertices, not a multiple of 3");
    std::vector<Triangle> tris;
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) tris.push_back({v[i], v[i + 1], v[i + 2]});
    return tris;
  }

  std::vector<Triangle> binary_stl(const std::vector<char>& data) const {
    if (data.size() < 84) fail("is too short for a binary STL (and is not ASCII STL)");
    std::uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(data[80 + i]);
    if (data.size() < 84 + 50ull * n)
      fail("says it has " + std::to_string(n) + " triangles but the file is too short for them");
    std::vector<Triangle> tris(n);
    for (std::uint32_t t = 0; t < n; ++t) {
      const char* rec = data.data() + 84 + 50ull * t + 12;  // skip the normal
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a) {
          float f;
          std::memcpy(&f, rec + 4 * (3 * k + a), 4);  // little-endian, as is this machine
          if (!std::isfinite(f)) fail("triangle " + std::to_string(t) + " has a non-finite coordinate");
          tris[t][k][a] = f;
        }
    }
    return tris;
  }

  std::vector<Triangle> obj(const std::string& text) const {
    std::vector<Vec3> verts;
    std::vector<Triangle> tris;
    each_line(text, [&](std::string_view line, std::size_t n) {
      auto t = tokens(line);
      if (t.empty()) return;
      if (t[0] == "v") {
        if (t.size() < 4) fail("a vertex needs three coordinates", n);
        verts.emplace_back(number(t[1], n), number(t[2], n), number(t[3], n));
      } else if (t[0] == "f") {
        if (t.size() < 4) fail("a face needs at least three vertices", n);
        std::vector<std::size_t> idx;
        for (std::size_t k = 1; k < t.size(); ++k) {
          const std::string_view s = t[k].substr(0, t[k].find('/'));
          long long i = 0;
          auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
          if (ec != std::errc() || ptr != s.data() + s.size() || i == 0)
            fail(quoted(t[k]) + " is not a vertex index", n);
          const long long z = i > 0 ? i - 1 : static_cast<long long>(verts.size()) + i;
          if (z < 0 || z >= static_cast<long long>(verts.size()))
            fail("vertex index " + std::to_string(i) + " is out of range (" +
                     std::to_string(verts.size()) + " vertices so far)", n);
          idx.push_back(static_cast<std::size_t>(z));
        }
        for (std::size_t k = 1; k + 1 < idx.size(); ++k)
          tris.push_back({verts[idx[0]], verts[idx[k]], verts[idx[k + 1]]});
      }
    });
    return tris;
  }

 private:
  std::string name_, field_;
};

}  // namespace

std::string first_open_edge(const std::vector<Triangle>& tris) {
  auto key = [](const Vec3& v) { return std::array<double, 3>{v.x(), v.y(), v.z()}; };
  std::map<std::array<double, 3>, int> ids;
  std::map<std::pair<int, int>, int> uses;
  auto id = [&](const Vec3& v) { return ids.emplace(key(v), static_cast<int>(ids.size())).first->second; };
  for (const auto& t : tris) {
    const int v[3] = {id(t[0]), id(t[1]), id(t[2])};
    for (int e = 0; e < 3; ++e) {
      const int a = v[e], b = v[(e + 1) % 3];
      if (a != b) ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<Vec3> by_id(ids.size());
  for (const auto& [k, i] : ids) by_id[i] = Vec3(k[0], k[1], k[2]);
  for (const auto& [edge, n] : uses) {
    if (n % 2 == 0) continue;
    std::ostringstream os;
    const Vec3& a = by_id[edge.first];
    const Vec3& b = by_id[edge.second];
    os << "(" << a.x() << ", " << a.y() << ", " << a.z() << ")-(" << b.x() << ", " << b.y() << ", "
       << b.z() << ") belongs to " << n << " triangle" << (n == 1 ? "" : "s");
    return os.str();
  }
  return {};
}

std::vector<Triangle> read_mesh(const std::filesystem::path& path, const std::string& field) {
  const std::string name = path.filename().string();
  MeshParser parser(name, field);
  std::ifstream in(path, std::ios::binary);
  if (!in) parser.fail("cannot be read (" + path.string() + ")");
  std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<Triangle> tris;
  if (ext == ".obj") {
    tris = parser.obj(std::string(data.begin(), data.end()));
  } else if (ext == ".stl") {
    std::string head(data.begin(), data.begin() + std::min<std::size_t>(data.size(), 1024));
    std::string lower5 = head.substr(0, 5);
    for (auto& c : lower5) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower5 == "solid" && head.find("facet") != std::string::npos)
      tris = parser.ascii_stl(std::string(data.begin(), data.end()));
    else
      tris = parser.binary_stl(data);
  } else {
    parser.fail("has an unknown extension '" + ext + "': expected .stl or .obj");
  }
  if (tris.empty()) parser.fail("has no triangles");
  if (const std::string open = first_open_edge(tris); !open.empty())
    parser.fail("is not a closed mesh (edge " + open +
                "); the inside/outside test needs a closed surface");
  return tris;
}

}  // namespace bowc
