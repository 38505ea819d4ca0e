// The XML checker the SVG tests rely on: it must reject what is not
// well-formed, or the SVG tests could not fail.
#include "xml_check.h"

#include <gtest/gtest.h>

namespace pathcast::plot::testing {
namespace {

TEST(XmlCheck, AcceptsWellFormedDocuments) {
  const XmlDocument d = parse_xml(
      "<?xml version=\"1.0\"?>\n<!-- c --><svg a=\"1\" b='x &amp; y'><g><line/><text>a &lt; b "
      "&#945;</text></g>"
      "<!-- inner --></svg>\n");
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.root.name, "svg");
  EXPECT_EQ(d.root.attr("b"), "x & y");
  ASSERT_EQ(d.root.find_all("text").size(), 1u);
  EXPECT_EQ(d.root.find_all("text")[0]->text, "a < b ?");
  EXPECT_EQ(d.root.find_all("line").size(), 1u);
}

TEST(XmlCheck, RejectsMalformedDocuments) {
  for (const char* bad : {
           "",                        // no root
           "<a>",                     // unclosed
           "<a></b>",                 // mismatched
           "<a><b></a></b>",          // badly nested
           "<a/><b/>",                // two roots
           "<a x=1/>",                // unquoted attribute
           "<a x=\"1\" x=\"2\"/>",    // duplicate attribute
           "<a x=\"1\"y=\"2\"/>",     // no space between attributes
           "<a>&nbsp;</a>",           // undefined entity
           "<a>AT&T</a>",             // bare ampersand
           "<a x=\"<\"/>",            // '<' in a value
           "<a><!-- a -- b --></a>",  // '--' in a comment
           "<1a/>",                   // bad name
           "<a>text",                 // unterminated content
       }) {
    const XmlDocument d = parse_xml(bad);
    EXPECT_FALSE(d.ok) << "accepted: " << bad;
  }
}

}  // namespace
}  // namespace pathcast::plot::testing
