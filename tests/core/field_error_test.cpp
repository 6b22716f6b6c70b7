// core/field_error.hpp: a message keeps its field names apart from its text, so a front end names
// them its way (a flag, a keyword) without searching the text; what() names them as the request does.
#include "core/field_error.hpp"

#include <gtest/gtest.h>

namespace pdw {
namespace {

// A front end's names: "--" and the field's name with '-' for '_'.
std::string as_flag(const std::string& field) {
  std::string flag = "--" + field;
  for (char& c : flag) c = c == '_' ? '-' : c;
  return flag;
}

TEST(FieldError, NamesItsFieldsAsTheRequestDoesOrAsTheFrontEndAsks) {
  const FieldError e(field("start_slope") + " 0.5 lies outside " + field("slopes") + " [0.1, 0.2]");
  EXPECT_STREQ(e.what(), "start_slope 0.5 lies outside slopes [0.1, 0.2]");
  EXPECT_EQ(e.field(), "start_slope");
  EXPECT_EQ(e.message().fields(), (std::vector<std::string>{"start_slope", "slopes"}));
  EXPECT_EQ(message_text_of(e, as_flag), "--start-slope 0.5 lies outside --slopes [0.1, 0.2]");
}

// Text that happens to spell a field's name is text: only the named parts are renamed (the
// Python module once replaced "--model" wherever it stood in a message, a walker's path too).
TEST(FieldError, TextThatSpellsAFieldIsNotRenamed) {
  const Message m = "walker file 'slopes.json': " + field("slopes") + " 'slopes'";
  EXPECT_EQ(m.text(as_flag), "walker file 'slopes.json': --slopes 'slopes'");
}

TEST(FieldError, OtherExceptionsAndPlainTextKeepTheirWhat) {
  EXPECT_EQ(message_text_of(std::runtime_error("disk full"), as_flag), "disk full");
  const FieldRefused refused("no field here");
  EXPECT_EQ(refused.field(), "");
  EXPECT_EQ(message_text_of(refused, as_flag), "no field here");
  // A message passed on by another error keeps its fields.
  const FieldError inner(field("mp4") + ": cannot write");
  const FieldError outer("size 64x64: " + message_of(inner));
  EXPECT_EQ(message_text_of(outer, as_flag), "size 64x64: --mp4: cannot write");
  EXPECT_EQ(outer.field(), "mp4");
}

}  // namespace
}  // namespace pdw
