#pragma once
// Names spelt out as a list for a message: "a, b or c" (last = " or "), "a and b" (" and ").
#include <string>
#include <vector>

namespace bowc {

inline std::string name_list(const std::vector<std::string>& names, const char* last) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? (i + 1 == names.size() ? last : ", ") : "") + names[i];
  return out;
}

}  // namespace bowc
