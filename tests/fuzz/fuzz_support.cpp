#include "fuzz_support.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/json_text.hpp"

namespace bowc::fuzz {

void check_refusal(const InputError& e) {
  // dump_json replaces invalid UTF-8; a message that is empty says nothing a person can act on.
  const std::string text = dump_json(nlohmann::json{{"field", e.field()}, {"message", e.what()}});
  if (std::string_view(e.what()).empty()) {
    std::fprintf(stderr, "an InputError without a message: %s\n", text.c_str());
    __builtin_trap();
  }
}

std::filesystem::path maps_dir() { return std::filesystem::path(BOWC_SOURCE_DIR) / "maps"; }

const std::filesystem::path& scratch_dir() {
  // Removed when the process exits, so that replaying seeds in every test run leaves nothing.
  static const struct Scratch {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bowc-fuzz-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } scratch;
  return scratch.dir;
}

std::filesystem::path write_scratch(const std::string& name, std::string_view bytes) {
  const auto path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace bowc::fuzz
