#pragma once
// One seeded generator per scenario, split into independent named streams: each consumer (input
// noise, turbulence, sensor noise, ...) draws from its own stream, so a run is bit-for-bit
// reproducible and adding a noise source never changes another source's samples.

#include <cstdint>
#include <random>
#include <string_view>

namespace slungsim {

class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t seed) : seed_(seed) {}

  /// An engine whose sequence depends only on (scenario seed, consumer name).
  std::mt19937_64 stream(std::string_view consumer) const {
    return std::mt19937_64(splitMix64(seed_ ^ splitMix64(fnv1a(consumer))));
  }
  std::uint64_t seed() const { return seed_; }

 private:
  static std::uint64_t fnv1a(std::string_view text) {
    std::uint64_t hash = 1469598103934665603ull;
    for (unsigned char c : text) {
      hash = (hash ^ c) * 1099511628211ull;
    }
    return hash;
  }
  static std::uint64_t splitMix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::uint64_t seed_;
};

}  // namespace slungsim
