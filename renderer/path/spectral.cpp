#include "path/spectral.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace pathcast::path {

void fft_radix2(std::vector<std::complex<double>>& data) {
  const std::size_t n = data.size();
  if (n == 0 || (n & (n - 1)) != 0) throw std::invalid_argument("fft_radix2: size must be a power of two");
  // Bit-reversal permutation.
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  // Butterflies. Twiddles are computed directly per stage (not by repeated
  // multiplication) so rounding does not accumulate over long transforms.
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2;
    const double angle = -2.0 * std::numbers::pi / static_cast<double>(len);
    std::vector<std::complex<double>> twiddle(half);
    for (std::size_t k = 0; k < half; ++k) twiddle[k] = std::polar(1.0, angle * static_cast<double>(k));
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < half; ++k) {
        // The product written out: std::complex's operator* goes through
        // __muldc3 (NaN/inf recovery) without -ffast-math, ~5× slower.
        const std::complex<double> u = data[start + k], a = data[start + k + half], w = twiddle[k];
        const std::complex<double> v(a.real() * w.real() - a.imag() * w.imag(),
                                     a.real() * w.imag() + a.imag() * w.real());
        data[start + k] = u + v;
        data[start + k + half] = u - v;
      }
    }
  }
}

double sparc(const std::vector<double>& samples, double sample_rate_hz, const SparcOptions& options) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (samples.size() < 2 || !(sample_rate_hz > 0.0)) return nan;

  std::size_t nfft = 1;
  while (nfft < samples.size()) nfft <<= 1;  // 2^ceil(log2 n)
  nfft <<= options.pad_level;
  std::vector<std::complex<double>> spectrum(nfft);
  std::copy(samples.begin(), samples.end(), spectrum.begin());
  fft_radix2(spectrum);

  std::vector<double> magnitude(nfft);
  for (std::size_t k = 0; k < nfft; ++k) magnitude[k] = std::abs(spectrum[k]);
  const double peak = *std::max_element(magnitude.begin(), magnitude.end());
  if (!(peak > 0.0)) return nan;

  // Bins with f_k = k·fs/N <= min(cut-off, Nyquist).
  const double bin_hz = sample_rate_hz / static_cast<double>(nfft);
  const double f_max = std::min(options.cutoff_hz, 0.5 * sample_rate_hz);
  const auto last_bin = static_cast<std::size_t>(std::floor(f_max / bin_hz + 1e-9));

  // Adaptive cut-off: first to last bin at or above the amplitude threshold.
  std::size_t lo = last_bin + 1, hi = 0;
  for (std::size_t k = 0; k <= last_bin && k < nfft; ++k) {
    if (magnitude[k] / peak >= options.amplitude_threshold) {
      lo = std::min(lo, k);
      hi = k;
    }
  }
  if (lo > hi || lo == hi) return nan;  // fewer than two bins: no arc

  const double band = static_cast<double>(hi - lo);  // in bins: Δf/f_c = 1/band
  double length = 0.0;
  for (std::size_t k = lo; k < hi; ++k) {
    const double dm = (magnitude[k + 1] - magnitude[k]) / peak;
    length += std::sqrt(1.0 / (band * band) + dm * dm);
  }
  return -length;
}

}  // namespace pathcast::path
