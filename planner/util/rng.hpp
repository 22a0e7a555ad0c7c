#pragma once
// A small, fast, seedable generator (xoshiro256**, seeded through splitmix64) whose stream
// is the same on every platform and standard library: deterministic planning must not
// depend on how libstdc++ implements std::uniform_real_distribution.
#include <cmath>
#include <cstdint>

namespace bowc {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) {
    for (auto& w : s_) w = splitmix(seed);
  }
  std::uint64_t next() {
    const std::uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>(uniform() * n); }
  double normal() {  // Box-Muller; one value per call keeps the stream simple
    double u1 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * uniform());
  }
  // An independent stream for worker i (seed-derived, so reproducible).
  static Rng for_worker(std::uint64_t seed, int worker) {
    return Rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(worker) * 0xD1B54A32D192ED03ULL + 1);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

}  // namespace bowc
