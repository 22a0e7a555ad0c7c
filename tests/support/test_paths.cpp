#include "support/test_paths.hpp"

#include <cstdlib>
#include <random>
#include <string>

namespace bowc::test {

std::filesystem::path source_dir() { return BOWC_SOURCE_DIR; }
std::filesystem::path maps_dir() { return source_dir() / "maps"; }

std::optional<std::filesystem::path> paper_maps_dir() {
  if (const char* env = std::getenv("BOWC_PAPER_MAPS")) return std::filesystem::path(env);
  auto p = source_dir().parent_path() / "shared" / "paper-maps";
  if (std::filesystem::exists(p / "problems.json")) return p;
  return std::nullopt;
}

std::optional<std::filesystem::path> dynobench_dir() {
  if (const char* env = std::getenv("BOWC_DYNOBENCH")) return std::filesystem::path(env);
  auto p = source_dir().parent_path() / "shared" / "dynobench";
  if (std::filesystem::exists(p / "envs")) return p;
  return std::nullopt;
}

std::optional<std::filesystem::path> verifier() {
  auto p = source_dir().parent_path() / "shared" / "tools" / "verify_traj.py";
  if (!std::filesystem::exists(p)) return std::nullopt;
  if (std::system("/usr/bin/python3 -c 'import numpy, yaml, PIL' >/dev/null 2>&1") != 0) return std::nullopt;
  return p;
}

std::filesystem::path temp_dir(const std::string& tag) {
  std::random_device rd;
  auto dir = std::filesystem::temp_directory_path() /
             ("bowc-" + tag + "-" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace bowc::test
