#include "io/yaml_document.h"

#include <sys/stat.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "base/format.h"
#include "base/text_mark.h"

namespace pathcast::io {

namespace {

std::string mib(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  return buf;
}

[[noreturn]] void too_large(const std::string& file, std::size_t bytes, const YamlLimits& limits) {
  throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
              "file too large (" +
                  (bytes > limits.max_bytes ? mib(bytes) : "more than " + mib(limits.max_bytes)) +
                  "): the limit for a YAML input is " + mib(limits.max_bytes));
}

std::string read_all(const std::string& path, const YamlLimits& limits) {
  auto no_input = [&](const std::string& why) {
    throw Error(ExitCode::NoInput, SourceMark{path, 0, 0}, why);
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) no_input(std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) no_input("cannot read: is a directory, expected a YAML file");
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > limits.max_bytes)
    too_large(path, static_cast<std::size_t>(st.st_size), limits);

  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) no_input(std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  std::vector<char> buf(1 << 16);
  // The size is checked again while reading: pipes and growing files have no
  // trustworthy st_size.
  while (true) {
    const std::size_t got = std::fread(buf.data(), 1, buf.size(), f);
    text.append(buf.data(), got);
    if (text.size() > limits.max_bytes) {
      std::fclose(f);
      too_large(path, text.size(), limits);
    }
    if (got < buf.size()) break;
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) no_input(std::string("cannot read: ") + std::strerror(err));
  return text;
}

// The first byte that cannot be in a YAML text (docs/formats.md#rules-common-to-every-file: inputs are
// UTF-8): malformed UTF-8, NUL or another control character than tab, LF, CR. Returns its offset, or npos.
std::size_t first_non_text_byte(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return i;
      ++i;
      continue;
    }
    std::size_t len;
    std::uint32_t cp;
    if ((c & 0xe0) == 0xc0)
      len = 2, cp = c & 0x1f;
    else if ((c & 0xf0) == 0xe0)
      len = 3, cp = c & 0x0f;
    else if ((c & 0xf8) == 0xf0)
      len = 4, cp = c & 0x07;
    else
      return i;
    if (i + len > s.size()) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xc0) != 0x80) return i;
      cp = (cp << 6) | (cc & 0x3f);
    }
    // Overlong forms, surrogates and values beyond Unicode are not UTF-8.
    static constexpr std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[len] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return i;
    i += len;
  }
  return std::string_view::npos;
}

// Where one document of the event stream starts, and where its root node is.
struct DocumentProbe : YAML::EventHandler {
  YAML::Mark start, root;
  bool has_root = false;
  void at(const YAML::Mark& m) {
    if (!has_root) root = m, has_root = true;
  }
  void OnDocumentStart(const YAML::Mark& m) override { start = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { at(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    at(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    at(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    at(m);
  }
  void OnMapEnd() override {}
};

// At most one document per file. The stream is walked here, without
// YAML::LoadAll: on a ',' outside a flow collection (`[1, 2],` at the top
// level) yaml-cpp 0.7's parser stops advancing and LoadAll collects null
// documents for ever, until memory runs out. A document that starts where
// the previous one did is that stuck parser. Returns whether there is a
// document at all (a file of comments has none).
bool check_one_document(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentProbe first, second, third;
  if (!parser.HandleNextDocument(first)) return false;
  if (!parser.HandleNextDocument(second)) return true;
  auto stuck = [&](const YAML::Mark& m) {
    const bool comma = m.pos >= 0 && static_cast<std::size_t>(m.pos) < text.size() && text[m.pos] == ',';
    throw_data_error(source_mark(file, &text, m), comma ? "invalid YAML: ',' outside a [ ] list or { } map"
                                                        : "invalid YAML: the parser cannot go on from here");
  };
  if (second.start.pos == first.start.pos) stuck(first.start);
  if (parser.HandleNextDocument(third) && third.start.pos == second.start.pos) stuck(second.start);
  throw_data_error(source_mark(file, &text, second.has_root ? second.root : second.start),
                   "a second YAML document starts here: expected exactly one document per file");
}

bool is_blank(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return false;
  return true;
}

}  // namespace

YamlDocument::YamlDocument(std::shared_ptr<const std::string> file, std::shared_ptr<const std::string> text,
                           std::optional<YAML::Node> root, bool blank)
    : file_(std::move(file)), text_(std::move(text)), root_(std::move(root)), blank_(blank) {}

YamlDocument YamlDocument::load_file(const std::string& path, const YamlLimits& limits) {
  return parse(read_all(path, limits), path, limits);
}

YamlDocument YamlDocument::parse(std::string_view text, const std::string& display_name,
                                 const YamlLimits& limits) {
  auto file = std::make_shared<const std::string>(display_name);
  if (text.size() > limits.max_bytes) too_large(display_name, text.size(), limits);
  if (text.starts_with("\xef\xbb\xbf")) text.remove_prefix(3);  // a UTF-8 byte-order mark is allowed

  if (const std::size_t bad = first_non_text_byte(text); bad != std::string_view::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[bad]));
    throw_data_error(mark_at_offset(display_name, text, bad),
                     std::string("not a YAML text file: expected UTF-8 text, found byte ") + byte);
  }

  auto copy = std::make_shared<const std::string>(text);
  std::optional<YAML::Node> root;
  try {
    if (check_one_document(*copy, display_name)) root = YAML::Load(*copy);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file"; say what is wrong.
    throw_data_error(
        source_mark(display_name, copy.get(), e.mark),
        "nesting too deep: YAML lists/maps nested more than " + std::to_string(e.depth() - 1) + " levels");
  } catch (const YAML::Exception& e) {
    throw_data_error(source_mark(display_name, copy.get(), e.mark), "invalid YAML: " + shown(e.msg, 200));
  }
  return YamlDocument(std::move(file), std::move(copy), std::move(root), is_blank(text));
}

YamlNode YamlDocument::root_map(std::string_view what) const {
  const SourceMark start{*file_, 1, 1};
  if (!root_) {
    throw_data_error(start, std::string(blank_ ? "empty file" : "no YAML content (only comments)") +
                                ": expected " + std::string(what));
  }
  YamlNode root(*root_, file_, "", text_);
  if (root.is_null()) throw_data_error(start, "empty document: expected " + std::string(what));
  if (!root.is_map()) root.fail_expected(what);
  return root;
}

}  // namespace pathcast::io
