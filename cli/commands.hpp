#pragma once
// The bowconnect subcommands. Each returns the process exit code: 0 success, 1 "ran but
// did not succeed" (e.g. not solved), 2 bad input (message on stderr).
#include <string>
#include <vector>

namespace bowc::cli {

int check_command(const std::vector<std::string>& args);
int render_command(const std::vector<std::string>& args);
int plan_command(const std::vector<std::string>& args);
int bench_command(const std::vector<std::string>& args);
int problems_command(const std::vector<std::string>& args);
int verify_command(const std::vector<std::string>& args);

}  // namespace bowc::cli
