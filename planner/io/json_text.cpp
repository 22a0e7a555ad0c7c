#include "io/json_text.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

#include "util/input_error.hpp"

namespace bowc {

namespace {
// Printable (JSON strings may not hold control characters) and unlikely in real input.
constexpr std::string_view kMarker = "__bowc_nonfinite_literal__:";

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
bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Where the scan is inside the document: one frame per open array or object, enough to name
// the field at which nesting went too deep.
struct Frame {
  bool object = false;
  std::size_t index = 0;  // arrays: the current element
  std::string key;        // objects: the current member's key, raw (escapes not decoded)
  bool expect_key = true;
};

// The path through the first few levels: enough to find the field, short enough to read.
std::string path_of(const std::vector<Frame>& stack) {
  std::string path;
  for (std::size_t level = 0; level < stack.size() && level < 6; ++level) {
    const Frame& f = stack[level];
    if (f.object) {
      if (f.expect_key) break;
      if (!path.empty()) path += '.';
      path += f.key;
    } else {
      path += '[';
      path += std::to_string(f.index);
      path += ']';
    }
  }
  return path;
}

// One pass over the text before nlohmann sees it: rewrites bare NaN/Infinity/-Infinity tokens
// (outside strings) into marker strings, and refuses nesting deeper than kMaxJsonDepth before
// anything recursive (a copy, a dump, a destructor) could overflow the stack on it.
std::string prepare(std::string_view in, const std::string& source) {
  std::string out;
  out.reserve(in.size());
  std::vector<Frame> stack;
  bool in_string = false, capturing_key = false;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < in.size()) {
        out += in[++i];
        if (capturing_key && stack.back().key.size() < 64) stack.back().key += {c, in[i]};
      } else if (c == '"') {
        in_string = false;
        capturing_key = false;
      } else if (capturing_key && stack.back().key.size() < 64) {
        stack.back().key += c;
      }
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        if (!stack.empty() && stack.back().object && stack.back().expect_key) {
          capturing_key = true;
          stack.back().key.clear();
        }
        out += c;
        continue;
      case '{':
      case '[':
        if (stack.size() >= kMaxJsonDepth) {
          const std::string field = path_of(stack);
          throw InputError(field, (field.empty() ? std::string() : field + ": ") + "JSON nested deeper than " +
                                      std::to_string(kMaxJsonDepth) + " levels in " + source + " (" +
                                      line_col(in, i) + "); nothing here needs more than a few",
                           true);
        }
        stack.emplace_back().object = c == '{';
        out += c;
        continue;
      case '}':
      case ']':
        if (!stack.empty()) stack.pop_back();
        out += c;
        continue;
      case ':':
        if (!stack.empty() && stack.back().object) stack.back().expect_key = false;
        out += c;
        continue;
      case ',':
        if (!stack.empty()) {
          if (stack.back().object) stack.back().expect_key = true;
          else ++stack.back().index;
        }
        out += c;
        continue;
      default:
        break;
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

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  const std::string marked = prepare(text, source);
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

std::string dump_json(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string nonfinite_literal(const nlohmann::json& j) {
  if (!j.is_string()) return {};
  const auto& s = j.get_ref<const std::string&>();
  if (s.rfind(kMarker, 0) != 0) return {};
  return s.substr(kMarker.size());
}

bool opens_with_brace(const std::filesystem::path& path) {
  std::ifstream in(path);
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

}  // namespace bowc
