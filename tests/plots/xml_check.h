// A small, strict XML well-formedness checker with a tiny DOM, enough to
// test our SVG without python or libxml: one root, balanced and properly
// nested tags, quoted and unique attributes, only the five predefined
// entities and numeric references, comments and one XML declaration.
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace pathcast::plot::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // character data directly inside, entities resolved
  std::vector<XmlElement> children;

  std::string attr(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
  // Every descendant (self included) with this name, in document order.
  void find_all(std::string_view tag, std::vector<const XmlElement*>& out) const {
    if (name == tag) out.push_back(this);
    for (const XmlElement& c : children) c.find_all(tag, out);
  }
  std::vector<const XmlElement*> find_all(std::string_view tag) const {
    std::vector<const XmlElement*> out;
    find_all(tag, out);
    return out;
  }
};

struct XmlDocument {
  bool ok = false;
  std::string error;  // "offset N: what"
  XmlElement root;
};

class XmlParser {
 public:
  explicit XmlParser(std::string_view s) : s_(s) {}

  XmlDocument parse() {
    XmlDocument doc;
    try {
      if (starts("<?xml")) {
        const auto end = s_.find("?>", i_);
        if (end == std::string_view::npos) fail("unterminated XML declaration");
        i_ = end + 2;
      }
      misc();
      if (!starts("<")) fail("no root element");
      doc.root = element();
      misc();
      if (i_ != s_.size()) fail("content after the root element");
      doc.ok = true;
    } catch (const std::string& e) {
      doc.error = e;
    }
    return doc;
  }

 private:
  [[noreturn]] void fail(const std::string& what) { throw "offset " + std::to_string(i_) + ": " + what; }
  bool starts(std::string_view p) const { return s_.substr(i_, p.size()) == p; }
  void spaces() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  // Whitespace and comments between elements.
  void misc() {
    for (;;) {
      spaces();
      if (!starts("<!--")) return;
      comment();
    }
  }
  void comment() {
    const auto end = s_.find("-->", i_ + 4);
    if (end == std::string_view::npos) fail("unterminated comment");
    if (s_.substr(i_ + 4, end - i_ - 4).find("--") != std::string_view::npos) fail("'--' inside a comment");
    i_ = end + 3;
  }
  static bool name_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':';
  }
  static bool name_char(char c) {
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }
  std::string name() {
    if (i_ >= s_.size() || !name_start(s_[i_])) fail("expected a name");
    const std::size_t b = i_;
    while (i_ < s_.size() && name_char(s_[i_])) ++i_;
    return std::string(s_.substr(b, i_ - b));
  }
  // Character data up to `stop` (or '<'), entities resolved.
  std::string chars(char stop) {
    std::string out;
    while (i_ < s_.size() && s_[i_] != stop && s_[i_] != '<') {
      if (s_[i_] != '&') {
        out += s_[i_++];
        continue;
      }
      const auto semi = s_.find(';', i_);
      if (semi == std::string_view::npos) fail("unterminated entity");
      const std::string_view ent = s_.substr(i_ + 1, semi - i_ - 1);
      if (ent == "amp")
        out += '&';
      else if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else if (ent.size() > 1 && ent[0] == '#')
        out += '?';  // numeric reference: valid, value unneeded
      else
        fail("unknown entity &" + std::string(ent) + ";");
      i_ = semi + 1;
    }
    return out;
  }
  XmlElement element() {
    XmlElement e;
    ++i_;  // '<'
    e.name = name();
    for (;;) {
      const std::size_t before = i_;
      spaces();
      if (starts("/>")) {
        i_ += 2;
        return e;
      }
      if (starts(">")) {
        ++i_;
        break;
      }
      if (i_ == before) fail("expected whitespace before an attribute");
      const std::string key = name();
      spaces();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      ++i_;
      spaces();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("unquoted value of attribute " + key);
      const char q = s_[i_++];
      std::string value = chars(q);
      if (i_ >= s_.size() || s_[i_] != q) fail("'<' or end of input inside attribute " + key);
      ++i_;
      if (!e.attributes.emplace(key, std::move(value)).second) fail("duplicate attribute " + key);
    }
    // Content: text, comments, children, then the matching end tag.
    for (;;) {
      e.text += chars('\0');
      if (i_ >= s_.size()) fail("unclosed element <" + e.name + ">");
      if (starts("<!--")) {
        comment();
      } else if (starts("</")) {
        i_ += 2;
        const std::string end = name();
        if (end != e.name) fail("</" + end + "> closes <" + e.name + ">");
        spaces();
        if (!starts(">")) fail("malformed end tag");
        ++i_;
        return e;
      } else {
        e.children.push_back(element());
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

inline XmlDocument parse_xml(std::string_view text) { return XmlParser(text).parse(); }

}  // namespace pathcast::plot::testing
