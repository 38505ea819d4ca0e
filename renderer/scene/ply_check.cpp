#include "scene/ply_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "base/format.h"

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
  bool face_indices = false;  // the vertex index list of a face
  bool item_signed = false, item_float = false;
};

// Assimp aborts (an assertion in its triangulation) on a face without a
// vertex; one or two are a point or a line, which it handles.
bool is_face_index_list(const std::string& element, const std::string& property) {
  return element == "face" && (property == "vertex_indices" || property == "vertex_index");
}

std::string empty_face(std::uint64_t row) {
  return "PLY face " + std::to_string(row) + " has no vertex indices (a face needs at least one)";
}

// Assimp reads the vertices a face names before pathcast sees its indices
// (triangulating a face of four or more, and in its post-processing of any
// face): an index out of range crashes it.
std::string polygon_index_out_of_range(std::uint64_t row, std::int64_t index, std::uint64_t vertices) {
  return "PLY face " + std::to_string(row) + " uses vertex " + std::to_string(index) +
         ", but there are only " + std::to_string(vertices) + " vertices";
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// The integer of `size` bytes stored at `p` (little or big endian): a list
// length or a vertex index, sign-extended for a signed type.
std::int64_t read_count(const unsigned char* p, int size, bool is_signed_type, bool big_endian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= std::uint64_t{p[big_endian ? size - 1 - i : i]} << (8 * i);
  if (is_signed_type && size < 8 && (v >> (8 * size - 1)) & 1) v |= ~std::uint64_t{0} << (8 * size);
  return static_cast<std::int64_t>(v);
}

std::uint64_t vertex_count(const std::vector<Element>& elements) {
  for (const Element& e : elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

// An ASCII body, read as whitespace-separated words: only what assimp does
// not report itself (a face without vertices, or whose vertex count is not a
// number, which assimp reads as 0). A short or otherwise malformed body is
// left to assimp, which reports it.
std::string ascii_body_problem(const std::vector<Element>& elements, const std::vector<unsigned char>& bytes,
                               std::size_t at) {
  // Assimp reads the text as a C string: a NUL ends it there.
  if (std::find(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end(), 0) != bytes.end())
    return "a NUL byte in the body of an ASCII PLY file";
  // Rows are lines, as assimp reads them (blank lines skipped); a word
  // missing from a row reads as 0 there.
  std::size_t line_end = at;
  auto next_row = [&] {
    at = line_end;
    while (at < bytes.size() && std::isspace(bytes[at])) ++at;
    line_end = at;
    while (line_end < bytes.size() && bytes[line_end] != '\n') ++line_end;
    return at < bytes.size();
  };
  auto next_word = [&](std::string& word) {
    while (at < line_end && std::isspace(bytes[at])) ++at;
    const std::size_t start = at;
    while (at < line_end && !std::isspace(bytes[at])) ++at;
    word.assign(bytes.begin() + static_cast<std::ptrdiff_t>(start),
                bytes.begin() + static_cast<std::ptrdiff_t>(at));
    if (word.empty()) word = "0";
  };
  auto whole = [](const std::string& w) {
    return w.find_first_not_of("0123456789") == std::string::npos && w.size() <= 18;
  };
  std::string word;
  const std::uint64_t vertices = vertex_count(elements);
  for (const Element& e : elements) {
    if (e.properties.empty()) continue;  // rows of nothing: no lines to read
    // Every row takes a line, so the loop ends with the text.
    for (std::uint64_t r = 0; r < e.count; ++r) {
      if (!next_row()) {
        // Assimp reads a face past the end of the text as one without vertices.
        // Before a face, any missing row leaves assimp reading faces from
        // the wrong lines, which trips its triangulation's assertion.
        return "PLY " + shown(e.name) + " " + std::to_string(r) + " is missing: the file ends first";
      }
      for (const Property& p : e.properties) {
        next_word(word);
        if (p.count_size == 0) continue;
        // Assimp reads a length that is not a number as 0: an empty face.
        if (p.face_indices && !whole(word))
          return "PLY face " + std::to_string(r) + ": expected the number of its vertex indices, found '" +
                 shown(word) + "'";
        if (!whole(word)) break;  // the rest of this row is assimp's to judge
        const std::uint64_t n = std::stoull(word);
        if (n == 0 && p.face_indices) return empty_face(r);
        // A row holds at most a word per byte: a larger count is cut short.
        for (std::uint64_t k = 0; k < n && at < line_end; ++k) {
          next_word(word);
          if (!p.face_indices) continue;
          // Anything but a whole number in range is refused: assimp reads a
          // word that is not one as some other number ("0-2", "-1").
          if (!whole(word))
            return "PLY face " + std::to_string(r) +
                   ": expected a vertex index (a whole number from 0), found '" + shown(word) + "'";
          const auto v = static_cast<std::int64_t>(std::stoull(word));
          if (static_cast<std::uint64_t>(v) >= vertices) return polygon_index_out_of_range(r, v, vertices);
        }
      }
    }
  }
  return "";
}

// One 'property' line of the header, added to the last element.
std::string read_property(const std::string& line, std::istringstream& words, const std::string& where,
                          std::vector<Element>& elements) {
  if (elements.empty()) return where + "a property before any element";
  std::string type, extra;
  words >> type;
  Property p;
  // Exactly the words of the format: assimp reads other lines otherwise
  // than we would, and the two must agree on the body's layout.
  if (type == "list") {
    std::string count_type, item_type, name;
    words >> count_type >> item_type >> name >> extra;
    if (name.empty() || !extra.empty())
      return where + "expected 'property list COUNT_TYPE TYPE NAME', found '" + shown(line) + "'";
    p.face_indices = is_face_index_list(elements.back().name, name);
    p.count_size = type_size(count_type);
    p.count_signed = is_signed(count_type);
    p.size = type_size(item_type);
    p.item_signed = is_signed(item_type);
    p.item_float =
        item_type == "float" || item_type == "float32" || item_type == "double" || item_type == "float64";
    if (p.count_size == 0 || p.count_size == 8 || p.size == 0)
      return where + "bad list property '" + shown(line) + "'";
    if (p.face_indices && p.item_float)
      return where + "face vertex indices must be integers, found '" + shown(line) + "'";
  } else {
    std::string name;
    words >> name >> extra;
    p.size = type_size(type);
    if (p.size == 0) return where + "unknown property type '" + shown(type) + "'";
    if (name.empty() || !extra.empty())
      return where + "expected 'property TYPE NAME', found '" + shown(line) + "'";
  }
  elements.back().properties.push_back(p);
  return "";
}

struct PlyHeader {
  std::vector<Element> elements;
  std::string format;
  std::size_t body = 0;  // offset of the first byte after "end_header\n"
};

// Header: lines up to "end_header". A problem, or "" with `h` filled.
std::string read_header(const std::vector<unsigned char>& bytes, PlyHeader& h) {
  std::vector<Element>& elements = h.elements;
  std::string& format = h.format;
  std::size_t& body = h.body;
  std::size_t pos = 0;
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
    // Assimp reads header words as C strings: a NUL ends a word for it, not
    // for us, and the two would read different headers.
    if (line.find('\0') != std::string::npos) return where + "a NUL byte in the header";
    if (line_no == 1) {
      if (line != "ply") return "not a PLY file (no 'ply' on its first line)";
    } else if (word == "format") {
      std::string version, extra;
      if (!format.empty()) return where + "a second 'format' line";
      words >> format >> version >> extra;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        return where + "unknown format '" + shown(format) + "'";
      if (version != "1.0" || !extra.empty())
        return where + "expected 'format " + format + " 1.0', found '" + shown(line) + "'";
    } else if (word == "element") {
      Element e;
      std::string count;
      std::string extra;
      words >> e.name >> count >> extra;
      if (!extra.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 10)
        return where + "expected 'element NAME COUNT', found '" + shown(line) + "'";
      e.count = std::stoull(count);
      elements.push_back(e);
    } else if (word == "property") {
      if (std::string problem = read_property(line, words, where, elements); !problem.empty()) return problem;
    } else if (word == "end_header") {
      // The body starts after this line for us; assimp starts it after the
      // word and the whitespace it skips, so anything more on the line would
      // make the two read the body from different bytes.
      if (line != "end_header")
        return where + "expected 'end_header' alone on its line, found '" + shown(line) + "'";
      body = pos;
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      return where + "unexpected '" + shown(word) + "'";
    }
  }
  return "";
}

// Binary body: every element's rows, list lengths read as they come.
std::string binary_body_problem(const std::vector<Element>& elements, const std::vector<unsigned char>& bytes,
                                std::size_t body, bool big) {
  const std::uint64_t vertices = vertex_count(elements);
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
        if (n == 0 && p.face_indices) return empty_face(r);
        at += static_cast<std::uint64_t>(p.count_size);
        if (static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.size) > size - at)
          return short_body();
        if (p.face_indices)
          for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t v = read_count(&bytes[at + k * p.size], p.size, p.item_signed, big);
            if (v < 0 || static_cast<std::uint64_t>(v) >= vertices)
              return polygon_index_out_of_range(r, v, vertices);
          }
        at += static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(p.size);
      }
  }
  return "";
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
  PlyHeader h;
  if (std::string problem = read_header(bytes, h); !problem.empty()) return problem;
  if (h.format.empty()) return "PLY header without a 'format' line";
  if (h.format == "ascii") return ascii_body_problem(h.elements, bytes, h.body);
  return binary_body_problem(h.elements, bytes, h.body, h.format == "binary_big_endian");
}

}  // namespace pathcast::scene
