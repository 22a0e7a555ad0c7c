#pragma once
// What every fuzz target shares. The rule they enforce: a reader refuses bad input with an
// InputError (which the CLI prints and the server answers with a 4xx); any other exception, a
// crash, a hang or a sanitizer report is a bug, and libFuzzer (or the replay driver) stops on it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "util/input_error.hpp"

namespace bowc::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The refusal must itself be printable: its message and field go out as JSON.
void check_refusal(const InputError& e);

template <typename F>
void refusing_is_fine(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    check_refusal(e);
  }
}

// The project's maps (the targets resolve relative map and mesh paths against it).
std::filesystem::path maps_dir();

// A directory of this process's own, for readers that take a path; made on first use and
// removed at exit.
const std::filesystem::path& scratch_dir();
// The bytes as scratch_dir()/name; returns its path.
std::filesystem::path write_scratch(const std::string& name, std::string_view bytes);

}  // namespace bowc::fuzz
