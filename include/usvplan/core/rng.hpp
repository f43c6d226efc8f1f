#pragma once
// Explicitly seeded random generator. There is no global generator anywhere in usvplan: every
// random choice takes an Rng from its caller, so a seed reproduces a run bit for bit. The
// distributions are written here (not std::uniform_real_distribution, whose algorithm the
// standard leaves to the library) so that results do not depend on the standard library.
#include <cstdint>
#include <random>

namespace usvplan {

/// SplitMix64 step: a good 64-bit mixer, used to derive independent seeds from (seed, stream).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(splitmix64(seed)) {}
  /// A generator for stream `stream` of `seed`: independent of the others, reproducible.
  static Rng stream(std::uint64_t seed, std::uint64_t stream) {
    return Rng(splitmix64(seed ^ splitmix64(stream + 0x632BE59BD9B4E019ull)));
  }

  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's unbiased method is overkill here; rejection).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t v;
    do { v = engine_(); } while (v >= limit);
    return v % n;
  }
  bool chance(double p) { return uniform() < p; }
  /// Standard normal by Box–Muller (no cached second value, so the stream stays simple).
  double normal();

 private:
  std::mt19937_64 engine_;
};

}  // namespace usvplan
