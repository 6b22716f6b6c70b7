#pragma once
// Text from users' names (stage names, file names, config values) made safe to print: a control
// character reaching a terminal can move the cursor, rewrite what was printed or retitle the
// window (ESC sequences), and in a video's tags it is garbage in every player.  Each is written as
// \xHH instead, visible and harmless.
#include <string>
#include <string_view>

namespace pdw {

// `text` with every control character written as \xHH: C0 (but the characters in `keep`, e.g.
// "\n" for a multi-line message), DEL, and C1 (U+0080..U+009F, two bytes in UTF-8).  Other bytes,
// UTF-8 letters among them, stay as they are.
inline std::string escape_controls(std::string_view text, std::string_view keep = {}) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&](unsigned char b) {
    out += "\\x";
    out += hex[b >> 4];
    out += hex[b & 15];
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    if ((b < 0x20 && keep.find(static_cast<char>(b)) == std::string_view::npos) || b == 0x7f) {
      escape(b);
    } else if (b == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
      escape(b);
      escape(static_cast<unsigned char>(text[++i]));
    } else {
      out += static_cast<char>(b);
    }
  }
  return out;
}

}  // namespace pdw
