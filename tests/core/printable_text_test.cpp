// Names made safe to print: every control character as \xHH, the ones asked to keep and all
// other text (UTF-8 letters too) as they are.
#include "core/printable_text.hpp"

#include <gtest/gtest.h>

namespace pdw {
namespace {

TEST(EscapeControls, ControlCharactersBecomeVisibleEscapes) {
  EXPECT_EQ(escape_controls("walk\x1b[2J\x1b]0;owned\x07"), "walk\\x1b[2J\\x1b]0;owned\\x07");
  EXPECT_EQ(escape_controls("a\nb\tc\rd\x7f"), "a\\x0ab\\x09c\\x0dd\\x7f");
  EXPECT_EQ(escape_controls("a\nb\x1b", "\n"), "a\nb\\x1b");
  EXPECT_EQ(escape_controls(std::string("nul\0x", 5)), "nul\\x00x");
  // C1 controls in UTF-8 (U+009B is a one-byte CSI on some terminals); letters stay.
  EXPECT_EQ(escape_controls("\xc2\x9b" "2J Calder\xc3\xb3n \xce\xbb"), "\\xc2\\x9b2J Calder\xc3\xb3n \xce\xbb");
  EXPECT_EQ(escape_controls("\xc2\xa0"), "\xc2\xa0");  // U+00A0 is not a control
  EXPECT_EQ(escape_controls(""), "");
}

}  // namespace
}  // namespace pdw
