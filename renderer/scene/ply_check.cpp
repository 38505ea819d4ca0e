#include "scene/ply_check.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace pathcast::scene {

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;  // far above any real header

// Bytes of a PLY scalar type, 0 when the name is not one.
int type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

bool is_signed(const std::string& t) {
  return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

struct Property {
  int size = 0;        // scalar, or the list's item
  int count_size = 0;  // list length type; 0 for a scalar
  bool count_signed = false;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// Header text as shown in a message: printable ASCII only (a binary file's
// bytes would break the one-line, UTF-8 error), at most 40 characters.
std::string shown(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += c >= 0x20 && c < 0x7f ? c : '?';
  return s.size() > 40 ? out + "..." : out;
}

// The list length stored at `p` (little or big endian), or -1 if negative.
std::int64_t read_count(const unsigned char* p, int size, bool is_signed_type, bool big_endian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= std::uint64_t{p[big_endian ? size - 1 - i : i]} << (8 * i);
  if (is_signed_type && (v >> (8 * size - 1)) & 1) return -1;
  return static_cast<std::int64_t>(v);
}

}  // namespace

bool looks_like_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[4] = {};
  in.read(head, 4);
  return in.gcount() == 4 && std::memcmp(head, "ply", 3) == 0 && (head[3] == '\n' || head[3] == '\r');
}

std::string ply_structure_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());

  // Header: lines up to "end_header".
  std::vector<Element> elements;
  std::string format;
  std::size_t pos = 0, body = 0;
  int line_no = 0;
  while (body == 0) {
    if (pos >= bytes.size() || pos > kMaxHeaderBytes)
      return "PLY header without 'end_header'" +
             std::string(pos > kMaxHeaderBytes ? " in its first 1 MiB" : " (the file ends first)");
    std::size_t end = pos;
    while (end < bytes.size() && bytes[end] != '\n') ++end;
    std::string line(bytes.begin() + static_cast<std::ptrdiff_t>(pos),
                     bytes.begin() + static_cast<std::ptrdiff_t>(end));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++line_no;
    std::istringstream words(line);
    std::string word;
    words >> word;
    const std::string where = "PLY header line " + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (line != "ply") return "not a PLY file (no 'ply' on its first line)";
    } else if (word == "format") {
      std::string version;
      words >> format >> version;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        return where + "unknown format '" + shown(format) + "'";
    } else if (word == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 10)
        return where + "expected 'element NAME COUNT', found '" + shown(line) + "'";
      e.count = std::stoull(count);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) return where + "a property before any element";
      std::string type;
      words >> type;
      Property p;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        p.count_size = type_size(count_type);
        p.count_signed = is_signed(count_type);
        p.size = type_size(item_type);
        if (p.count_size == 0 || p.count_size == 8 || p.size == 0)
          return where + "bad list property '" + shown(line) + "'";
      } else {
        p.size = type_size(type);
        if (p.size == 0) return where + "unknown property type '" + shown(type) + "'";
      }
      elements.back().properties.push_back(p);
    } else if (word == "end_header") {
      body = pos;
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      return where + "unexpected '" + shown(word) + "'";
    }
  }
  if (format.empty()) return "PLY header without a 'format' line";
  if (format == "ascii") return "";  // assimp reports short or bad ASCII bodies itself

  // Binary body: every element's rows, list lengths read as they come.
  const bool big = format == "binary_big_endian";
  const std::uint64_t size = bytes.size();
  std::uint64_t at = body;
  for (const Element& e : elements) {
    bool fixed = true;
    std::uint64_t row = 0;
    for (const Property& p : e.properties) {
      fixed = fixed && p.count_size == 0;
      row += static_cast<std::uint64_t>(p.size);
    }
    auto short_body = [&] {
      return "binary PLY body shorter than its header says (element '" + shown(e.name) + "' of " +
             std::to_string(e.count) + " runs past the end of the file)";
    };
    if (fixed) {
      // Both at most ~2^40 here (count < 10^10, row <= 8 * properties): no overflow.
      if (e.properties.size() > 100000 || row * e.count > size - at) return short_body();
      at += row * e.count;
      continue;
    }
    for (std::uint64_t r = 0; r < e.count; ++r)
      for (const Property& p : e.properties) {
        if (p.count_size == 0) {
          if (static_cast<std::uint64_t>(p.size) > size - at) return short_body();
          at += static_cast<std::uint64_t>(p.size);
          continue;
        }
        if (static_cast<std::uint64_t>(p.count_size) > size - at) return short_body();
        const std::int64_t n = read_count(&bytes[at], p.count_size, p.count_signed, big);
        if (n < 0) return "binary PLY: a negative list length in element '" + shown(e.name) + "'";
        at += static_cast<std::uint64_t>(p.count_size);
        if (static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.size) > size - at)
          return short_body();
        at += static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.size);
      }
  }
  return "";
}

}  // namespace pathcast::scene
