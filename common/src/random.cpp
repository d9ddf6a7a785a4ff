#include "soarsim/common/random.hpp"

#include <cmath>

namespace soarsim {
namespace {

__extension__ typedef unsigned __int128 uint128;

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

using detail::counter_hash;
using detail::to_unit;

// The ziggurat of Marsaglia and Tsang (2000), 256 layers, in the form given by
// Doornik (2005, "An improved ziggurat method"). Tables are built once from
// exp/log; draws take one uniform and one layer index on the fast path (98.8 %).
struct Ziggurat : detail::ZigguratLayers {
  static constexpr int kLayers = 256;
  static constexpr double kR = 3.6541528853610088;      // start of the tail
  static constexpr double kArea = 0.00492867323399;     // area of each layer

  Ziggurat() {
    double f = std::exp(-0.5 * kR * kR);
    x[0] = kArea / f;
    x[1] = kR;
    for (int i = 2; i < kLayers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(kArea / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    x[kLayers] = 0.0;
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }

  // bits() yields independent uniform 64-bit words.
  template <class Bits>
  double draw(Bits&& bits) const {
    for (;;) {
      const std::uint64_t b = bits();
      const int layer = static_cast<int>(b & 0xff);
      const double u = 2.0 * to_unit(b) - 1.0;  // the top 53 bits, on [-1, 1)
      if (std::abs(u) < ratio[layer]) return u * x[layer];
      if (layer == 0) return tail(bits, u < 0.0);
      const double xx = u * x[layer];
      const double f0 = std::exp(-0.5 * (x[layer] * x[layer] - xx * xx));
      const double f1 = std::exp(-0.5 * (x[layer + 1] * x[layer + 1] - xx * xx));
      if (f1 + to_unit(bits()) * (f0 - f1) < 1.0) return xx;
    }
  }

  template <class Bits>
  static double tail(Bits&& bits, bool negative) {
    for (;;) {
      // 1 - to_unit(.) is on (0, 1]: the logarithms are finite.
      const double a = -std::log(1.0 - to_unit(bits())) / kR;
      const double b = -std::log(1.0 - to_unit(bits()));
      if (2.0 * b > a * a) return negative ? -(kR + a) : kR + a;
    }
  }
};

const Ziggurat& ziggurat() {
  static const Ziggurat table;
  return table;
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
  return ziggurat().draw([this] { return next_u64(); });
}

namespace detail {

const ZigguratLayers& build_ziggurat_layers() { return ziggurat(); }

double hashed_normal_full(StreamKey key, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t draw = 0;
  return ziggurat().draw([&] { return counter_hash(key, a, b, c, draw++); });
}

}  // namespace detail

}  // namespace soarsim
