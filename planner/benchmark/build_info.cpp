#include "benchmark/build_info.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include "bowc_build_info.h"

namespace bowc {

nlohmann::json build_record() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {{"commit", BOWC_GIT_COMMIT}, {"build_type", BOWC_BUILD_TYPE}, {"host", host}, {"date", date}};
}

}  // namespace bowc
