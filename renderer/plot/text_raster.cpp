#include "plot/text_raster.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <filesystem>

#include "base/error.h"

namespace pathcast::plot {
namespace {

// Decodes one UTF-8 character at s[i], advancing i; 0xFFFD for a bad sequence.
char32_t next_codepoint(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  const int extra = b0 < 0x80 ? 0 : (b0 >> 5) == 0x6 ? 1 : (b0 >> 4) == 0xE ? 2 : (b0 >> 3) == 0x1E ? 3 : -1;
  if (extra < 0 || i + extra >= s.size()) {  // a lead byte without its continuation bytes
    ++i;
    return 0xFFFD;
  }
  char32_t cp = extra == 0 ? b0 : (b0 & (0x3F >> extra));
  for (int k = 1; k <= extra; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  i += extra + 1;
  return cp;
}

const char* ascii_for(char32_t cp) {
  static constexpr const char* kGreekLower[] = {
      "alpha", "beta",   "gamma",   "delta", "epsilon", "zeta",    "eta",  "theta", "iota",
      "kappa", "lambda", "mu",      "nu",    "xi",      "omicron", "pi",   "rho",   "sigma",
      "sigma", "tau",    "upsilon", "phi",   "chi",     "psi",     "omega"};
  static constexpr const char* kGreekUpper[] = {
      "Alpha", "Beta",   "Gamma",   "Delta", "Epsilon", "Zeta",    "Eta",  "Theta", "Iota",
      "Kappa", "Lambda", "Mu",      "Nu",    "Xi",      "Omicron", "Pi",   "Rho",   "?",
      "Sigma", "Tau",    "Upsilon", "Phi",   "Chi",     "Psi",     "Omega"};
  if (cp >= 0x3B1 && cp <= 0x3C9) return kGreekLower[cp - 0x3B1];
  if (cp >= 0x391 && cp <= 0x3A9) return kGreekUpper[cp - 0x391];
  switch (cp) {
    case 0xB2:
      return "^2";
    case 0xB3:
      return "^3";
    case 0xB9:
      return "^1";
    case 0xB0:
      return " deg";
    case 0xB7:
    case 0x22C5:
      return "*";
    case 0xD7:
      return "x";
    case 0x2212:
    case 0x2013:
      return "-";
    case 0x2014:
      return "--";
    case 0x2192:
      return "->";
    case 0x2190:
      return "<-";
    case 0x2248:
      return "~";
    case 0x2264:
      return "<=";
    case 0x2265:
      return ">=";
    case 0x2018:
    case 0x2019:
      return "'";
    case 0x201C:
    case 0x201D:
      return "\"";
    case 0x2026:
      return "...";
    case 0xA0:
      return " ";
    default:
      return "?";
  }
}

}  // namespace

std::string ascii_fallback(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const char32_t cp = next_codepoint(s, i);
    if (cp < 0x80)
      out += static_cast<char>(cp);
    else
      out += ascii_for(cp);
  }
  return out;
}

Font::Font(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec))
    throw Error(ExitCode::NoInput, SourceMark{path_, 0, 0},
                "font file not found (install fonts-dejavu-core or pass another .ttf)");
  // text_size returns an undefined ROI when FreeType cannot use the file.
  if (!OIIO::ImageBufAlgo::text_size("Hg", 16, path_).defined())
    throw Error(ExitCode::NoInput, SourceMark{path_, 0, 0}, "not a font file FreeType can read");
}

double Font::width(std::string_view utf8, int size_px) const {
  if (utf8.empty()) return 0.0;
  const std::string text = ascii_fallback(utf8);
  const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, size_px, path_);
  return r.defined() ? static_cast<double>(r.xend) : 0.0;
}

TextMask Font::mask(std::string_view utf8, int size_px) const {
  TextMask m;
  if (utf8.empty()) return m;
  const std::string text = ascii_fallback(utf8);
  const OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, size_px, path_);
  if (!r.defined()) throw Error(ExitCode::Internal, SourceMark{path_, 0, 0}, "cannot measure text");
  // One pixel of slack on every side: FreeType's anti-aliasing may spill.
  const int pad = 1;
  m.origin_x = pad - std::min(0, r.xbegin);
  m.origin_y = pad - r.ybegin;
  m.width = m.origin_x + std::max(r.xend, 1) + pad;
  m.height = m.origin_y + std::max(r.yend, 0) + pad;
  OIIO::ImageBuf buf(OIIO::ImageSpec(m.width, m.height, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::zero(buf);
  const float white = 1.0f;
  if (!OIIO::ImageBufAlgo::render_text(buf, m.origin_x, m.origin_y, text, size_px, path_,
                                       OIIO::cspan<float>(&white, 1), OIIO::ImageBufAlgo::TextAlignX::Left,
                                       OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, OIIO::ROI::All(),
                                       1))  // one thread: a label is too small to share out
    throw Error(ExitCode::Internal, SourceMark{path_, 0, 0}, "cannot render text: " + buf.geterror());
  m.coverage.resize(static_cast<std::size_t>(m.width) * m.height);
  buf.get_pixels(OIIO::ROI(0, m.width, 0, m.height, 0, 1, 0, 1), OIIO::TypeDesc::FLOAT, m.coverage.data());
  return m;
}

TextMask rotated_ccw(const TextMask& m) {
  // Source (x, y) lands at (y, W-1-x): the top of the letters faces left.
  TextMask r;
  r.width = m.height;
  r.height = m.width;
  r.origin_x = m.origin_y;
  r.origin_y = m.width - 1 - m.origin_x;
  r.coverage.resize(m.coverage.size());
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      r.coverage[static_cast<std::size_t>(m.width - 1 - x) * r.width + y] = m.at(x, y);
  return r;
}

}  // namespace pathcast::plot
