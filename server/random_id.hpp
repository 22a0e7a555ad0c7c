#pragma once
// 16 random hex digits: run ids, and the reply lists of commands between replicas. Unguessable
// enough that ids made by different replicas never meet.
#include <cstdio>
#include <mutex>
#include <random>
#include <string>

namespace bowc::server {

inline std::string random_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard lock(m);
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(rng()));
  return b;
}

}  // namespace bowc::server
