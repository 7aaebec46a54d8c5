#pragma once
//! A seeded generator whose sequence is the same on every platform (splitmix64): a seed names one mesh
//! in the CLI, the app and the tests alike. (std::uniform_real_distribution and std::shuffle differ
//! between libstdc++ and libc++.)

#include <cstdint>
#include <utility>
#include <vector>

namespace ddg {

class Random {
public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  //! Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  //! Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool coin() { return (next() >> 63) != 0; }
  //! Fisher–Yates shuffle.
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[std::size_t(next() % i)]);
  }

private:
  std::uint64_t state_;
};

}  // namespace ddg
