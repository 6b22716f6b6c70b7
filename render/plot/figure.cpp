#include "render/plot/figure.hpp"

#include <algorithm>
#include <charconv>

#include "core/pixel_size.hpp"

namespace pdw::plot {

std::string_view extension(Format format) {
  switch (format) {
    case Format::png: return "png";
    case Format::svg: return "svg";
  }
  return "?";
}

std::vector<std::string> Figure::output_files() const {
  std::vector<std::string> files;
  for (Format f : formats) files.push_back(name + "." + std::string(extension(f)));
  return files;
}

std::vector<Format> parse_formats(std::string_view list) {
  std::vector<Format> formats;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const auto item = list.substr(start, comma == std::string_view::npos ? list.npos : comma - start);
    Format f;
    if (item == "png") {
      f = Format::png;
    } else if (item == "svg") {
      f = Format::svg;
    } else {
      throw OptionError(field("formats") + ": '" + std::string(item) +
                        "' is not a figure format (expected png, svg or png,svg)");
    }
    if (std::find(formats.begin(), formats.end(), f) != formats.end()) {
      throw OptionError(field("formats") + ": '" + std::string(item) + "' is listed twice");
    }
    formats.push_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return formats;
}

FigureSize parse_size(std::string_view text) {
  const auto size = parse_pixel_size(text);
  if (!size || size->width < 64 || size->width > 8192 || size->height < 64 || size->height > 8192)
    throw OptionError(field("size") + ": '" + std::string(text) + "' is not WxH with 64 <= W, H <= 8192 (e.g. 800x600)");
  return {size->width, size->height};
}

}  // namespace pdw::plot
