#include "interop/gltf_document.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "base/error.h"
#include "base/format.h"

namespace pathcast::interop {

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

[[noreturn]] void fail_file(const std::string& file, const std::string& message) {
  throw Error(ExitCode::DataError, SourceMark{file, 0, 0}, message);
}

// The JSON and BIN chunks of a GLB container (glTF 2.0 §4.4).
void split_glb(const std::string& file, const std::string& bytes, std::string& json, std::string& bin,
               bool& has_bin) {
  if (bytes.size() < 20) fail_file(file, "GLB: file shorter than its 12-byte header and first chunk header");
  if (u32(bytes, 4) != 2)
    fail_file(file, "GLB: expected container version 2, found " + std::to_string(u32(bytes, 4)));
  const std::uint32_t length = u32(bytes, 8);
  if (length != bytes.size())
    fail_file(file, "GLB: the header says " + std::to_string(length) + " bytes, the file has " +
                        std::to_string(bytes.size()));
  std::size_t at = 12;
  int chunk = 0;
  while (at < bytes.size()) {
    if (at + 8 > bytes.size())
      fail_file(file, "GLB: chunk " + std::to_string(chunk) + " header is cut short");
    const std::uint32_t size = u32(bytes, at), type = u32(bytes, at + 4);
    if (size > bytes.size() - at - 8)
      fail_file(file, "GLB: chunk " + std::to_string(chunk) + " says " + std::to_string(size) +
                          " bytes, only " + std::to_string(bytes.size() - at - 8) + " remain");
    const std::string data = bytes.substr(at + 8, size);
    if (chunk == 0) {
      if (type != kChunkJson) fail_file(file, "GLB: the first chunk must be JSON");
      json = data;
    } else if (chunk == 1 && type == kChunkBin) {
      bin = data;
      has_bin = true;
    }  // other chunks: ignored, as the specification asks
    at += 8 + size;
    ++chunk;
  }
  if (chunk == 0) fail_file(file, "GLB: no JSON chunk");
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// URIs in glTF are percent-encoded (RFC 3986).
std::string percent_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

std::string load_buffer(const JsonRef& buffer, const std::string& file, const std::string* glb_bin,
                        std::size_t index) {
  const std::size_t declared = static_cast<std::size_t>(
      buffer.get("byteLength").integer([](std::int64_t v) { return v >= 1; }, "a byte length >= 1"));
  std::string bytes;
  if (auto uri_ref = buffer.find("uri")) {
    const std::string uri = uri_ref->string();
    if (uri.rfind("data:", 0) == 0) {
      const auto comma = uri.find(',');
      if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos)
        uri_ref->fail("expected a base64 data URI ('data:application/octet-stream;base64,…')");
      if (!decode_base64(std::string_view(uri).substr(comma + 1), bytes))
        uri_ref->fail("the base64 data holds a character outside the base64 alphabet");
    } else {
      if (uri.find("://") != std::string::npos)
        uri_ref->fail("expected a relative file name or a data URI, found a URL " +
                      describe(uri_ref->json()));
      const std::string name = percent_decode(uri);
      // %XX escapes can spell any bytes; a file name we cannot quote in a
      // message (docs/cli.md#messages) is refused where it stands.
      if (valid_utf8(name) != name)
        uri_ref->fail("expected a file name that is UTF-8 once its %XX escapes are decoded, found " +
                      describe(uri_ref->json()));
      const std::filesystem::path p = std::filesystem::path(file).parent_path() / name;
      bytes = read_file_bytes(p.string());
    }
  } else {
    if (index != 0 || glb_bin == nullptr)
      buffer.fail("missing 'uri' (only buffer 0 of a .glb may omit it, for the GLB's BIN chunk)");
    bytes = *glb_bin;
  }
  if (bytes.size() < declared)
    buffer.get("byteLength")
        .fail("says " + std::to_string(declared) + " bytes, but the data holds " +
              std::to_string(bytes.size()));
  bytes.resize(declared);  // a GLB chunk may be padded to 4 bytes
  return bytes;
}

struct ComponentType {
  std::size_t size;  // bytes; 0 for a type not read
  bool is_float;
  bool is_signed;
};

// The glTF componentType codes animation data may use, and how to read them.
struct ComponentCode {
  std::int64_t code;
  ComponentType type;
};
constexpr ComponentCode kComponentTypes[] = {
    {5126, {4, true, true}},    // float
    {5120, {1, false, true}},   // byte
    {5121, {1, false, false}},  // unsigned byte
    {5122, {2, false, true}},   // short
    {5123, {2, false, false}},  // unsigned short
};

}  // namespace

bool decode_base64(std::string_view text, std::string& out) {
  out.clear();
  out.reserve(text.size() / 4 * 3);
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=')
      break;
    else
      return false;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return true;
}

std::string encode_base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

GltfDocument GltfDocument::load(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  std::string json_text, bin;
  bool has_bin = false;
  if (bytes.size() >= 4 && u32(bytes, 0) == kGlbMagic)
    split_glb(path, bytes, json_text, bin, has_bin);
  else
    json_text = bytes;
  nlohmann::json json = parse_json(json_text, path);
  const JsonRef root(json, path);
  if (!root.is_object()) root.fail_expected("a glTF asset (a JSON object with an 'asset' member)");
  const JsonRef asset = root.get("asset");
  const std::string version = asset.get("version").string();
  if (version.rfind("2.", 0) != 0)
    asset.get("version").fail("expected glTF version \"2.x\", found " +
                              describe(asset.get("version").json()));
  std::vector<std::string> buffers;
  if (auto list = root.find("buffers")) {
    const auto items = list->items();
    for (std::size_t i = 0; i < items.size(); ++i)
      buffers.push_back(load_buffer(items[i], path, has_bin ? &bin : nullptr, i));
  }
  return GltfDocument(path, std::move(json), std::move(buffers));
}

std::vector<double> GltfDocument::read_accessor(const JsonRef& from, const std::string& type,
                                                bool normalized_ok) const {
  const JsonRef accessors = root().get("accessors");
  const std::size_t index = from.index(accessors.size(), "accessors");
  const JsonRef a = accessors.at(index);
  const std::size_t components = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
  if (a.get("type").string() != type)
    a.get("type").fail_expected("\"" + type + "\" (as " + from.pointer() + " needs)");
  const std::int64_t ct =
      a.get("componentType").integer([](std::int64_t) { return true; }, "a component type");
  ComponentType c{0, false, false};
  for (const ComponentCode& known : kComponentTypes)
    if (known.code == ct) c = known.type;
  const bool normalized = a.find("normalized") && a.get("normalized").boolean();
  if (c.size == 0 || (!c.is_float && !(normalized_ok && normalized)))
    a.get("componentType")
        .fail_expected(normalized_ok ? "5126 (float) or a normalized 5120/5121/5122/5123"
                                     : "5126 (float), which glTF requires here");
  if (a.has("sparse")) a.get("sparse").fail("sparse accessors are not supported for animation data");
  const std::size_t count = static_cast<std::size_t>(a.get("count").integer(
      [](std::int64_t v) { return v >= 1 && v <= (1 << 28); }, "a count from 1 to 2^28"));
  std::vector<double> out(count * components, 0.0);
  const auto view_ref = a.find("bufferView");
  if (!view_ref) return out;  // no bufferView and no sparse: all zeros (§3.6.2.2)

  const JsonRef views = root().get("bufferViews");
  const JsonRef view = views.at(view_ref->index(views.size(), "bufferViews"));
  const std::size_t buffer = view.get("buffer").index(buffers_.size(), "buffers");
  const auto nonneg = [](std::int64_t v) { return v >= 0; };
  const std::size_t view_offset =
      view.find("byteOffset")
          ? static_cast<std::size_t>(view.get("byteOffset").integer(nonneg, "an offset >= 0"))
          : 0;
  const std::size_t view_length = static_cast<std::size_t>(
      view.get("byteLength").integer([](std::int64_t v) { return v >= 1; }, "a byte length >= 1"));
  if (view_offset > buffers_[buffer].size() || view_length > buffers_[buffer].size() - view_offset)
    view.fail("bytes " + std::to_string(view_offset) + " to " + std::to_string(view_offset + view_length) +
              " lie outside buffer " + std::to_string(buffer) + " of " +
              std::to_string(buffers_[buffer].size()) + " bytes");
  const std::size_t element = c.size * components;
  std::size_t stride = element;
  if (auto s = view.find("byteStride"))
    stride =
        static_cast<std::size_t>(s->integer([](std::int64_t v) { return v >= 4 && v <= 252 && v % 4 == 0; },
                                            "a stride from 4 to 252, a multiple of 4"));
  if (stride < element) view.get("byteStride").fail("is smaller than one " + type + " element");
  const std::size_t offset =
      a.find("byteOffset") ? static_cast<std::size_t>(a.get("byteOffset").integer(nonneg, "an offset >= 0"))
                           : 0;
  if (offset % c.size != 0) a.get("byteOffset").fail("is not a multiple of the component size");
  if (offset > view_length || (count - 1) * stride + element > view_length - offset)
    a.fail(std::to_string(count) + " " + type + " elements from byte " + std::to_string(offset) +
           " do not fit in bufferView of " + std::to_string(view_length) + " bytes");

  const unsigned char* base =
      reinterpret_cast<const unsigned char*>(buffers_[buffer].data()) + view_offset + offset;
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < components; ++k) {
      const unsigned char* p = base + i * stride + k * c.size;
      double v = 0.0;
      if (c.is_float) {
        float f;
        std::memcpy(&f, p, 4);
        if (!std::isfinite(f)) a.fail("element " + std::to_string(i) + " is not a finite number");
        v = f;
      } else if (c.size == 1) {
        v = c.is_signed ? std::max(static_cast<std::int8_t>(*p) / 127.0, -1.0) : *p / 255.0;
      } else {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        v = c.is_signed ? std::max(static_cast<std::int16_t>(u) / 32767.0, -1.0) : u / 65535.0;
      }
      out[i * components + k] = v;
    }
  }
  return out;
}

}  // namespace pathcast::interop
