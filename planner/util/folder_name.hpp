#pragma once
// The folder a relative file name was looked up in, spelt out for an error message.
#include <filesystem>
#include <string>
#include <system_error>

namespace bowc {

// "" (a bare file name's parent) is the working folder; std::filesystem::absolute throws on
// it, which turned a missing mesh of `bowconnect check x.json` into an internal error.
inline std::string folder_name(const std::filesystem::path& dir) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(dir.empty() ? std::filesystem::path(".") : dir, ec);
  return (ec ? dir : abs).lexically_normal().string();
}

}  // namespace bowc
