#include "args.hpp"

#include <cmath>
#include <stdexcept>

namespace bowc::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& value_flags,
           const std::set<std::string>& bool_flags) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string flag = a, inline_value;
    bool has_inline = false;
    if (auto eq = a.find('='); eq != std::string::npos) {
      flag = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    if (bool_flags.count(flag)) {
      if (has_inline) throw UsageError(flag + " takes no value");
      present_.insert(flag);
      continue;
    }
    if (!value_flags.count(flag)) throw UsageError("unknown option " + flag + " (see bowconnect --help)");
    present_.insert(flag);
    if (has_inline) {
      values_.emplace(flag, inline_value);
      continue;
    }
    // A value flag takes every following word up to the next flag ("--planner a b c").
    std::size_t taken = 0;
    while (i + 1 < argv.size() && argv[i + 1].rfind("--", 0) != 0) {
      values_.emplace(flag, argv[++i]);
      ++taken;
      if (flag != "--problem" && flag != "--planner" && flag != "--model") break;
    }
    if (taken == 0) throw UsageError(flag + " needs a value");
  }
}

std::optional<std::string> Args::value(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::values(const std::string& flag) const {
  std::vector<std::string> out;
  for (auto [it, end] = values_.equal_range(flag); it != end; ++it) out.push_back(it->second);
  return out;
}

bool Args::has(const std::string& flag) const { return present_.count(flag) > 0; }

double Args::number(const std::string& flag, double fallback) const {
  auto v = value(flag);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used != v->size() || !std::isfinite(d)) throw std::invalid_argument("");
    return d;
  } catch (const std::exception&) {
    throw UsageError(flag + " must be a finite number (got '" + *v + "')");
  }
}

long Args::integer(const std::string& flag, long fallback) const {
  auto v = value(flag);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const long n = std::stol(*v, &used);
    if (used != v->size()) throw std::invalid_argument("");
    return n;
  } catch (const std::exception&) {
    throw UsageError(flag + " must be an integer (got '" + *v + "')");
  }
}

}  // namespace bowc::cli
