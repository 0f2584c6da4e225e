#pragma once
// Counter-based randomness: every number is a hash of (seed, pixel, sample,
// dimension), so a pixel's samples never depend on which thread, tile or crop
// rendered it. No state is carried between pixels.

#include <Eigen/Core>
#include <cstdint>

namespace cf::render {

/// The splitmix64 finaliser: a bijective 64-bit mix with full avalanche.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform numbers for one (pixel, sample): the i-th call returns
/// hash(seed, x, y, sample, i) mapped to [0, 1).
class PixelSampler {
 public:
  PixelSampler(std::uint64_t seed, int x, int y, int sample) : PixelSampler(seed_key(seed), x, y, sample) {}

  /// The image's part of every pixel's key: mixed once per image, not per sample.
  struct SeedKey {
    std::uint64_t value;
  };
  static SeedKey seed_key(std::uint64_t seed) { return {mix64(seed)}; }
  /// The image's and the pixel's part of every sample's key: mixed once per pixel.
  struct PixelKey {
    std::uint64_t value;
  };
  static PixelKey pixel_key(SeedKey key, int x, int y) {
    return {mix64(key.value ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) |
                               static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32))};
  }
  /// The same sampler as PixelSampler(seed, x, y, sample) for key = seed_key(seed).
  PixelSampler(SeedKey key, int x, int y, int sample) : PixelSampler(pixel_key(key, x, y), sample) {}
  /// The same sampler as PixelSampler(key, x, y, sample) for pixel = pixel_key(key, x, y).
  PixelSampler(PixelKey pixel, int sample)
      : m_key(mix64(pixel.value ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(sample)))) {}

  /// Next number in [0, 1) (53 random bits).
  double next() {
    // splitmix64's own stream from state m_key: one mix per number (the
    // former mix64(key ^ mix64(dim)) spent two on it).
    const std::uint64_t h = mix64(m_key + m_dim++ * 0x9E3779B97F4A7C15ull);
    return static_cast<double>(h >> 11) * 0x1.0p-53;
  }
  Eigen::Vector2d next2() {
    const double a = next();
    return {a, next()};
  }
  /// Passes over n numbers without computing them: the ones after are those
  /// that drawing n would have left (the stream is counter-based).
  void skip(std::uint64_t n) { m_dim += n; }
  /// How many numbers were drawn (the next dimension).
  std::uint64_t dimension() const { return m_dim; }

 private:
  std::uint64_t m_key;
  std::uint64_t m_dim = 0;
};

}  // namespace cf::render
