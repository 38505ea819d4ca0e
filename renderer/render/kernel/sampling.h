// Random numbers as pure functions (docs/quality.md#samples): every value is
// a hash of its inputs, never state that depends on thread or tile order, so
// a pixel is a function of its inputs alone. Samples are Owen-scrambled
// Sobol points (a (0,2)-sequence in base 2), scrambled per pixel and
// dimension by a hash of (pixel x, y, dimension) — not of the frame number,
// so a camera that holds still sees the same samples in every frame and its
// frames are identical instead of flickering.
// Everything is integer or plain IEEE float arithmetic (no libm), so it is
// the same on every lane, thread and machine.
#pragma once

#include <cmath>
#include <cstdint>

#include "base/hash.h"

namespace pathcast::render {

inline std::uint32_t rotl32(std::uint32_t x, int r) { return (x << r) | (x >> (32 - r)); }

// MurmurHash3-style mixing of five words, then its 32-bit finaliser.
inline std::uint32_t hash5(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
                           std::uint32_t e) {
  std::uint32_t h = 0x9747b28cu;
  const std::uint32_t words[5] = {a, b, c, d, e};
  for (std::uint32_t k : words) {
    k *= 0xcc9e2d51u;
    k = rotl32(k, 15);
    k *= 0x1b873593u;
    h ^= k;
    h = rotl32(h, 13);
    h = h * 5u + 0xe6546b64u;
  }
  h ^= 20u;
  return murmur3_fmix32(h);
}

// The random bits of (frame, pixel, sample, dimension).
inline std::uint32_t random_bits(int frame, int x, int y, int sample, int dimension) {
  return hash5(static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(x),
               static_cast<std::uint32_t>(y), static_cast<std::uint32_t>(sample),
               static_cast<std::uint32_t>(dimension));
}

// 32 random bits -> [0, 1): the top 24 bits, exactly representable in float.
inline float unit_float(std::uint32_t bits) { return static_cast<float>(bits >> 8) * 0x1.0p-24f; }

// The (0,2)-sequence in base 2 (Sobol's first two dimensions): any 2^m
// consecutive points from 0 put one point in every elementary interval of
// area 2^-m. A per-pixel XOR (digital shift) keeps that property.
inline std::uint32_t van_der_corput(std::uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return i;
}
inline std::uint32_t sobol2(std::uint32_t i) {
  std::uint32_t r = 0;
  for (std::uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
    if (i & 1u) r ^= v;
  return r;
}

// Burley, "Practical Hash-based Owen Scrambling" (JCGT 2020): the
// Laine–Karras permutation on the bit-reversed value is a nested uniform
// (Owen) scramble of all 32 bits, seeded by `seed`. Unlike an XOR shift it
// also decorrelates the low bits between pixels, and it keeps the
// (0,2)-sequence's stratification: any 2^m consecutive points from 0 still
// put one point in every elementary interval of area 2^-m.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
  return van_der_corput(laine_karras_permutation(van_der_corput(x), seed));
}

// The scramble seed of one pixel and dimension: the frame is left out on
// purpose (a held camera gives identical frames; see the header comment).
inline std::uint32_t pixel_seed(int x, int y, int dimension) {
  return hash5(0x5eedu, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
               static_cast<std::uint32_t>(dimension), 0u);
}

// Point i of a pixel's 2D Owen-scrambled Sobol sequence, as 32-bit fixed
// point in [0, 1)²: seeds from pixel_seed of two dimensions.
inline void sobol_2d(std::uint32_t i, std::uint32_t seed_u, std::uint32_t seed_v, std::uint32_t& u,
                     std::uint32_t& v) {
  u = owen_scramble(van_der_corput(i), seed_u);
  v = owen_scramble(sobol2(i), seed_v);
}

// sin and cos of 2π·turns for turns in [0, 1): quadrant reduction and
// Taylor polynomials on [−π/4, π/4] (error < 4e-7), plain arithmetic and
// selects only, so the compiler can vectorise it across lanes.
inline void sincos_turns(float turns, float& s, float& c) {
  const float q = turns * 4.0f;                                         // [0, 4)
  const int quadrant = static_cast<int>(q + 0.5f);                      // nearest quarter turn, 0..4
  const float x = (q - static_cast<float>(quadrant)) * 1.57079632679f;  // [−π/4, π/4]
  const float x2 = x * x;
  const float sp = x * (1.0f + x2 * (-1.0f / 6 + x2 * (1.0f / 120 + x2 * (-1.0f / 5040))));
  const float cp = 1.0f + x2 * (-0.5f + x2 * (1.0f / 24 + x2 * (-1.0f / 720 + x2 * (1.0f / 40320))));
  // sin(k·π/2 + x), cos(k·π/2 + x) for k = quadrant mod 4.
  const int k = quadrant & 3;
  const float s0 = (k & 1) ? cp : sp;
  const float c0 = (k & 1) ? sp : cp;
  s = (k & 2) ? -s0 : s0;
  c = (k == 1 || k == 2) ? -c0 : c0;
}

// A cosine-weighted direction about the unit normal n from (u, v) in [0,1)²
// (pdf cos θ / π), in world space. The tangent frame is the branchless one of
// Duff et al., "Building an Orthonormal Basis, Revisited" (JCGT 2017).
inline void cosine_direction(const float n[3], float u, float v, float d[3]) {
  const float r = std::sqrt(u);
  float s, c;
  sincos_turns(v, s, c);
  const float lx = r * c, ly = r * s;
  const float lz = std::sqrt(1.0f - u > 0.0f ? 1.0f - u : 0.0f);
  const float sign = n[2] >= 0.0f ? 1.0f : -1.0f;
  const float a = -1.0f / (sign + n[2]);
  const float b = n[0] * n[1] * a;
  const float t1[3] = {1.0f + sign * n[0] * n[0] * a, sign * b, -sign * n[0]};
  const float t2[3] = {b, sign + n[1] * n[1] * a, -n[1]};
  for (int k = 0; k < 3; ++k) d[k] = lx * t1[k] + ly * t2[k] + lz * n[k];
}

}  // namespace pathcast::render
