#include "io/json_text.hpp"

#include <fstream>
#include <sstream>

#include "util/input_error.hpp"

namespace bowc {

namespace {
// Printable (JSON strings may not hold control characters) and unlikely in real input.
constexpr std::string_view kMarker = "__bowc_nonfinite_literal__:";

bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Rewrites bare NaN/Infinity/-Infinity tokens (outside strings) into marker strings.
std::string mark_nonfinite(std::string_view in) {
  std::string out;
  out.reserve(in.size());
  bool in_string = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < in.size()) out += in[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    for (std::string_view tok : {"-Infinity", "Infinity", "NaN", "-NaN"}) {
      if (in.substr(i, tok.size()) == tok && (i == 0 || !is_ident(in[i - 1])) &&
          (i + tok.size() >= in.size() || !is_ident(in[i + tok.size()]))) {
        out += '"';
        out += kMarker;
        out += tok;
        out += '"';
        i += tok.size() - 1;
        goto next;
      }
    }
    out += c;
  next:;
  }
  return out;
}

std::string line_col(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + " column " + std::to_string(col);
}
}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  const std::string marked = mark_nonfinite(text);
  try {
    return nlohmann::json::parse(marked);
  } catch (const nlohmann::json::parse_error& e) {
    // Positions refer to the marked text; close enough once markers are rare, and exact
    // when there are none (the usual case for a syntax error).
    std::string what = e.what();
    if (auto p = what.find("syntax error while parsing value - "); p != std::string::npos)
      what = what.substr(p + 35);
    else if (auto q = what.find(": "); q != std::string::npos)
      what = what.substr(q + 2);
    throw InputError("", "malformed JSON in " + source + ": " + what + " (" +
                             line_col(text, e.byte == 0 ? 0 : e.byte - 1) + ")",
                     true);
  } catch (const nlohmann::json::out_of_range& e) {
    // e.g. 1e999: a number too large for a double is unusable anywhere in a problem.
    std::string what = e.what();
    if (auto q = what.find("] "); q != std::string::npos) what = what.substr(q + 2);
    throw InputError("", "malformed JSON in " + source + ": " + what + " (numbers must fit a double)", true);
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& field) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(field, "cannot read '" + path.string() + "': " +
                                (std::filesystem::exists(path) ? "permission denied" : "no such file"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_json_text(ss.str(), path.filename().string());
}

std::string nonfinite_literal(const nlohmann::json& j) {
  if (!j.is_string()) return {};
  const auto& s = j.get_ref<const std::string&>();
  if (s.rfind(kMarker, 0) != 0) return {};
  return s.substr(kMarker.size());
}

}  // namespace bowc
