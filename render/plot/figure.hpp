#pragma once
// A figure as plain text: the gnuplot script (FIGURE.gp) and the data it plots (FIGURE.dat).
// Builders (return_map_figure.hpp, step_figures.hpp, trajectory_figures.hpp,
// evolution_figures.hpp) make these from plain numbers; gnuplot_runner.hpp writes and runs them.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/field_error.hpp"

namespace pdw::plot {

enum class Format { png, svg };
std::string_view extension(Format format);  // "png", "svg"

struct FigureSize {
  int width = 800;   // pixels (PNG) or SVG user units
  int height = 600;
};

struct FigureOptions {
  FigureSize size;
  std::vector<Format> formats{Format::png, Format::svg};
  std::string font = "DejaVu Sans,11";
};

struct Figure {
  std::string name;    // file stem: name.gp, name.dat, name.png, name.svg
  std::string script;  // gnuplot commands; reads name.dat from the script's own folder
  std::string data;    // whitespace-separated columns, blocks split by two blank lines
  std::vector<Format> formats;
  std::vector<std::string> output_files() const;  // "name.png", "name.svg" in format order
};

// A figure option that does not parse; the message names its field (formats, size).
struct OptionError : FieldError {
  using FieldError::FieldError;
};

// "png,svg", "svg", ... (no duplicates, at least one).  Throws OptionError naming the bad item.
std::vector<Format> parse_formats(std::string_view list);
// "WxH" with 64 <= W, H <= 8192.  Throws OptionError naming the value.
FigureSize parse_size(std::string_view text);

}  // namespace pdw::plot
