#pragma once
/// Seeded random streams: one --seed, split into independent named streams, so that adding a random draw in
/// one module never changes the numbers another module sees.
///
///     core::RandomStreams streams(options.seed);
///     std::mt19937_64 placement = streams.stream("world.placement");

#include <cstdint>
#include <random>
#include <string_view>

namespace saphari::core {

/// SplitMix64 (Steele, Lea, Flood 2014): a bijective mixer, used to derive well-spread stream seeds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// FNV-1a over bytes: stable across runs, compilers and platforms, unlike std::hash.
constexpr std::uint64_t stable_hash(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t seed) : seed_(seed) {}
  std::uint64_t seed() const noexcept { return seed_; }
  /// The seed of the stream called name: the same for the same (seed, name), whatever else was drawn.
  std::uint64_t stream_seed(std::string_view name) const { return splitmix64(seed_ ^ splitmix64(stable_hash(name))); }
  std::mt19937_64 stream(std::string_view name) const { return std::mt19937_64(stream_seed(name)); }

 private:
  std::uint64_t seed_;
};

}  // namespace saphari::core
