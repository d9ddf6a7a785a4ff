#pragma once
/// @file
/// Random streams: one per consumer, derived from (run seed, stream name, index),
/// with portable variates (our own transforms; never std::*_distribution, whose
/// algorithms differ between standard libraries). No global state.
///
/// Two kinds of generator:
///  - RandomStream: a sequential xoshiro256** stream, for consumers that draw in
///    a fixed order (PoI placement, the thermal generator, births).
///  - hashed_uniform01 / hashed_normal: stateless, counter-based variates for
///    values that must not depend on who asked first or how often (the noise of
///    a wind-map cell at a given epoch).

#include <cstdint>
#include <string_view>

namespace soarsim {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// FNV-1a hash of a stream name.
constexpr std::uint64_t name_hash(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Identity of one random stream of one run.
struct StreamKey {
  std::uint64_t value = 0;
};

/// The key of stream `name`[`index`] in a run seeded with `seed`.
constexpr StreamKey stream_key(std::uint64_t seed, std::string_view name, std::uint64_t index = 0) {
  return StreamKey{mix64(mix64(mix64(seed) ^ name_hash(name)) ^ index)};
}

/// Sequential generator (xoshiro256**, Blackman and Vigna 2018) with portable variates.
class RandomStream {
 public:
  explicit RandomStream(StreamKey key);
  RandomStream(std::uint64_t seed, std::string_view name, std::uint64_t index = 0)
      : RandomStream(stream_key(seed, name, index)) {}

  std::uint64_t next_u64();
  /// Uniform on [0, 1), 53 random bits.
  double uniform01();
  /// Uniform on [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer on [0, n). @pre n > 0.
  std::uint64_t uniform_index(std::uint64_t n);
  /// Standard normal (256-layer ziggurat, Marsaglia and Tsang 2000).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// True with probability p (p <= 0: never; p >= 1: always).
  bool bernoulli(double p) { return uniform01() < p; }

 private:
  std::uint64_t s_[4];
};

namespace detail {

/// One round of SplitMix64 mixing over the key and the counters, each counter
/// multiplied by its own odd constant first so that neighbouring counters land
/// far apart (tests check the mean, variance and neighbour correlation).
constexpr std::uint64_t counter_hash(StreamKey key, std::uint64_t a, std::uint64_t b,
                                     std::uint64_t c, std::uint64_t draw) {
  return mix64(key.value ^ (a * 0x9e3779b97f4a7c15ULL) ^ (b * 0xc2b2ae3d27d4eb4fULL) ^
               (c * 0x165667b19e3779f9ULL) ^ (draw * 0xd6e8feb86659fd93ULL));
}

constexpr double to_unit(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// The layers of the 256-layer normal ziggurat (Marsaglia and Tsang 2000).
struct ZigguratLayers {
  double x[257];
  double ratio[256];
};
const ZigguratLayers& build_ziggurat_layers();
inline const ZigguratLayers& ziggurat_layers() {
  static const ZigguratLayers& layers = build_ziggurat_layers();
  return layers;
}

double hashed_normal_full(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c);

}  // namespace detail

/// Uniform on [0, 1) from the counters alone: the same arguments, the same value.
inline double hashed_uniform01(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return detail::to_unit(detail::counter_hash(key, a, b, c, 0));
}

/// Standard normal (ziggurat) from the counters alone: the same arguments, the
/// same value. The ziggurat's fast path (98.8 % of draws) is inline; the rest is
/// the full draw, which starts with the same first word and so gives the same value.
inline double hashed_normal(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const std::uint64_t bits = detail::counter_hash(key, a, b, c, 0);
  const detail::ZigguratLayers& z = detail::ziggurat_layers();
  const auto layer = static_cast<unsigned>(bits & 0xff);
  const double u = 2.0 * detail::to_unit(bits) - 1.0;
  if (u < z.ratio[layer] && u > -z.ratio[layer]) return u * z.x[layer];
  return detail::hashed_normal_full(key, a, b, c);
}

}  // namespace soarsim
