#pragma once
// Where tests find the project's maps and the shared paper maps. The paper maps are
// benchmark data that is not ours to ship: tests that need them skip when they are absent.
#include <filesystem>
#include <optional>

namespace bowc::test {
std::filesystem::path source_dir();
std::filesystem::path maps_dir();
// ../shared/paper-maps beside the checkout, when present.
std::optional<std::filesystem::path> paper_maps_dir();
// ../shared/dynobench beside the checkout (Dynobench's envs, models and reference solutions), when present.
std::optional<std::filesystem::path> dynobench_dir();
// ../shared/tools/verify_traj.py, when present and python3 (Debian's /usr/bin/python3 with numpy, yaml, PIL) can run it.
std::optional<std::filesystem::path> verifier();
// A fresh temporary directory for one test.
std::filesystem::path temp_dir(const std::string& tag);
}  // namespace bowc::test
