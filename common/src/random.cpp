#include "soarsim/common/random.hpp"

#include <cmath>

namespace soarsim {
namespace {

__extension__ typedef unsigned __int128 uint128;

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

constexpr double to_unit(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

// Marsaglia's polar method over any source of uniforms on [0, 1).
template <class Uniform>
double polar_normal(Uniform&& uniform01) {
  for (;;) {
    const double u = 2.0 * uniform01() - 1.0;
    const double v = 2.0 * uniform01() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

std::uint64_t counter_hash(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c,
                           std::uint64_t draw) {
  return mix64(mix64(mix64(mix64(key.value ^ a) ^ b) ^ c) ^ draw);
}

}  // namespace

RandomStream::RandomStream(StreamKey key) {
  // Seed the 256-bit state with SplitMix64, as the xoshiro authors recommend.
  std::uint64_t x = key.value;
  for (auto& word : s_) {
    x += 0x9e3779b97f4a7c15ULL;
    word = mix64(x);
  }
}

std::uint64_t RandomStream::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform01() { return to_unit(next_u64()); }

double RandomStream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

std::uint64_t RandomStream::uniform_index(std::uint64_t n) {
  // Lemire's multiply-and-reject: exact, no modulo bias.
  for (;;) {
    const uint128 m = static_cast<uint128>(next_u64()) * n;
    const auto low = static_cast<std::uint64_t>(m);
    if (low >= (-n) % n) return static_cast<std::uint64_t>(m >> 64);
  }
}

double RandomStream::normal() {
  return polar_normal([this] { return uniform01(); });
}

double hashed_uniform01(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return to_unit(counter_hash(key, a, b, c, 0));
}

double hashed_normal(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t draw = 0;
  return polar_normal([&] { return to_unit(counter_hash(key, a, b, c, draw++)); });
}

}  // namespace soarsim
