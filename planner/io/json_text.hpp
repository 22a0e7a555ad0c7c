#pragma once
// Reading JSON text from users. Standard JSON has no NaN or Infinity, but Python's json
// module (and many hand-edited files) write them; rather than failing with "syntax error
// at byte 312", bare NaN / Infinity / -Infinity tokens are read as marker strings, so that
// field validation can say "start[2] must be a finite number (got NaN)".
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace bowc {

// Deeper nesting than any of our formats needs is refused before parsing: recursive code
// (copies, dumps) on a 10^6-deep array would overflow the stack.
inline constexpr std::size_t kMaxJsonDepth = 64;

// Throws InputError("", "malformed JSON in <source>: <what>, at line L column C"), or
// InputError(<field>, ...) when nesting passes kMaxJsonDepth at <field>.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);
// Reads and parses a file; a missing or unreadable file is an InputError too.
nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& field = "");
// Whether the file's first non-blank character is '{': ours are JSON objects, and a file
// that is not may be one of Dynobench's YAML problems or solutions.
bool opens_with_brace(const std::filesystem::path& path);

// j as text, with any invalid UTF-8 in its strings replaced by U+FFFD instead of throwing:
// for output that echoes what users sent (error messages, paths, logs).
std::string dump_json(const nlohmann::json& j, int indent = -1);

// The marker string a non-finite literal becomes, or empty when j is not one.
std::string nonfinite_literal(const nlohmann::json& j);

}  // namespace bowc
