// What an MP4 of a walker says about itself: names reach its tags with control characters
// escaped, and the walker by its file name, not the path it was made at.
#include "io/video_tags.hpp"

#include <gtest/gtest.h>

namespace pdw::io {
namespace {

TEST(VideoTags, ControlCharactersAreEscapedAndNoPathIsKept) {
  SimResult r;
  r.reason = "fell\x1b[2J";
  const auto tags = video_tags("/home/someone/private/run\x1b]0;x\x07/best\nof.json", Walker{}, r, "64x64");
  bool comment = false;
  for (const auto& [key, value] : tags) {
    for (char c : value) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << key << ": " << value;
    EXPECT_EQ(value.find("/home/someone"), std::string::npos) << key << ": " << value;
    if (key == "title") {
      EXPECT_EQ(value, "pdw gait: best\\x0aof.json");
    }
    if (key == "comment") {
      comment = true;
      EXPECT_EQ(value.rfind("pdw walker best\\x0aof.json: ", 0), 0u) << value;
      EXPECT_NE(value.find("(fell\\x1b[2J)"), std::string::npos) << value;
    }
  }
  EXPECT_TRUE(comment);
}

}  // namespace
}  // namespace pdw::io
