#pragma once
// A deliberately small command-line parser: positional arguments and --flag [value]
// options, with errors that name the flag. Every subcommand declares the flags it takes.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace bowc::cli {

class Args {
 public:
  // value_flags take a value ("--out FILE"); bool_flags do not. Unknown flags throw.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& value_flags,
       const std::set<std::string>& bool_flags = {});
  const std::vector<std::string>& positional() const { return positional_; }
  std::optional<std::string> value(const std::string& flag) const;
  std::vector<std::string> values(const std::string& flag) const;  // a repeated or multi-valued flag
  bool has(const std::string& flag) const;
  double number(const std::string& flag, double fallback) const;
  long integer(const std::string& flag, long fallback) const;

 private:
  std::vector<std::string> positional_;
  std::multimap<std::string, std::string> values_;
  std::set<std::string> present_;
};

// Thrown for bad command lines and bad input; main() prints the message and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace bowc::cli
