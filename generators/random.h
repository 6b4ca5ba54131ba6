// Deterministic randomness for the generators.
//
// The same seed and parameters must give byte-identical files on every machine, so nothing
// here uses std::uniform_real_distribution, std::normal_distribution or any other standard
// distribution: their algorithms are implementation-defined and differ between standard
// libraries. The engine is SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom
// number generators", OOPSLA 2014; constants of Vigna's reference implementation), whose
// output is fully specified by 64-bit unsigned arithmetic, and every conversion to a double
// is written out here: (x >> 11) * 2^-53 is an exact operation, and the affine map to [a, b)
// is two correctly rounded IEEE operations -- provided the compiler does not contract them into
// one fused multiply-add. GCC contracts by default in C++ (even with -std=c++20) whenever the
// target has FMA: baseline x86-64 has none, so nothing is contracted there, but a build for
// -march=haswell or aarch64 must add -ffp-contract=off for the generators to stay byte-identical.
//
// Independent streams (one per polygon, per retry, per corpus item) come from sub_seed(),
// so that changing one parameter does not shift the random numbers of unrelated parts more
// than necessary, and a retry after a rejected attempt is itself a deterministic function of
// (seed, attempt).
#pragma once

#include <cstdint>

namespace drlab::generators {

// The SplitMix64 output function (a bijective 64-bit mixer).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A seed for stream `stream` derived from `seed`; distinct streams give unrelated sequences.
inline std::uint64_t sub_seed(std::uint64_t seed, std::uint64_t stream) {
  return mix64(seed ^ mix64(stream + 0x632be59bd9b4e019ULL));
}

// base^n by repeated multiplication (n >= 0): IEEE-exact steps, so no libm dependence (std::pow
// is not required to be correctly rounded). Used for the damping of retries.
inline double power(double base, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= base;
  return r;
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  // Uniform on [0, 1), a multiple of 2^-53 (exact conversion).
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform on [a, b] (b itself only through rounding); a <= b.
  double uniform(double a, double b) {
    const double v = a + (b - a) * uniform01();
    return v > b ? b : v;
  }
  // Uniform integer in [0, n), n > 0, without modulo bias (rejection of the top partial block).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      const std::uint64_t x = next();
      if (x >= limit) return x % n;
    }
  }
  // Uniform integer in [lo, hi], lo <= hi.
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
  }

 private:
  std::uint64_t state_;
};

}  // namespace drlab::generators
