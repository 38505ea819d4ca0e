// 32-bit integer hash finalisers: pure functions of their input, with good
// avalanche, for the renderer's samples (render/kernel/sampling.h) and the
// PNG dither (output/frame_writer.cpp). Both are the same three
// xor-shift rounds with two multiplies between them; only the constants differ.
#pragma once

#include <cstdint>

namespace pathcast {

template <unsigned S1, std::uint32_t M1, unsigned S2, std::uint32_t M2, unsigned S3>
constexpr std::uint32_t xorshift_multiply(std::uint32_t v) {
  v ^= v >> S1;
  v *= M1;
  v ^= v >> S2;
  v *= M2;
  v ^= v >> S3;
  return v;
}

// MurmurHash3's 32-bit finaliser (fmix32).
constexpr std::uint32_t murmur3_fmix32(std::uint32_t h) {
  return xorshift_multiply<16, 0x85ebca6bu, 13, 0xc2b2ae35u, 16>(h);
}

// "lowbias32", found by Chris Wellons' hash prospector: a lower bias than fmix32.
constexpr std::uint32_t lowbias32(std::uint32_t v) {
  return xorshift_multiply<16, 0x7feb352du, 15, 0x846ca68bu, 16>(v);
}

static_assert(murmur3_fmix32(1u) == 0x514e28b7u, "MurmurHash3 fmix32 reference value");

}  // namespace pathcast
