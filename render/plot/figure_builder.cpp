#include "render/plot/figure_builder.hpp"

#include <stdexcept>

#include "render/plot/gnuplot_text.hpp"

namespace pdw::plot {

std::string index(int block) { return "index " + std::to_string(block); }

FigureBuilder::FigureBuilder(std::string name, std::string description, FigureOptions options)
    : name_(std::move(name)), description_(std::move(description)), options_(std::move(options)) {
  if (options_.formats.empty()) throw std::invalid_argument("figure '" + name_ + "': no formats");
}

int FigureBuilder::add_block(std::string_view comment,
                             const std::vector<std::vector<double>>& columns) {
  if (columns.empty() || columns.front().empty()) {
    throw std::invalid_argument("figure '" + name_ + "': empty data block '" +
                                std::string(comment) + "'");
  }
  const std::size_t rows = columns.front().size();
  for (const auto& c : columns) {
    if (c.size() != rows) {
      throw std::invalid_argument("figure '" + name_ + "': columns of block '" +
                                  std::string(comment) + "' differ in length");
    }
  }
  // gnuplot separates data sets ("index") by two blank lines.
  if (blocks_ > 0) data_ += "\n\n";
  data_ += "# index " + std::to_string(blocks_) + ": ";
  for (char c : comment) data_ += (c == '\n' || c == '\r') ? ' ' : c;
  data_ += '\n';
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) data_ += ' ';
      data_ += number(columns[k][r]);
    }
    data_ += '\n';
  }
  return blocks_++;
}

void FigureBuilder::command(std::string line) { commands_.push_back(std::move(line)); }
void FigureBuilder::title(std::string_view text) { command("set title " + single_quoted(text)); }
void FigureBuilder::xlabel(std::string_view text) { command("set xlabel " + single_quoted(text)); }
void FigureBuilder::ylabel(std::string_view text) { command("set ylabel " + single_quoted(text)); }
void FigureBuilder::plot(std::string element) { elements_.push_back(std::move(element)); }

Figure FigureBuilder::finish() const {
  if (elements_.empty()) throw std::invalid_argument("figure '" + name_ + "': nothing to plot");
  std::string s;
  s += "# pdw figure " + name_ + ": ";
  for (char c : description_) s += (c == '\n' || c == '\r') ? ' ' : c;
  s += "\n";
  s += "# Written by `pdw plot`; the data are in " + name_ + ".dat beside this file.\n";
  s += "# Re-run or restyle: edit the settings below, then `gnuplot " + name_ + ".gp`\n";
  s += "# (from this folder or any other: files are found relative to this script).\n";
  s += "dir = ''\n";
  s += "if (exists('ARG0')) { i = strlen(ARG0); "
       "while (i > 0 && ARG0[i:i] ne '/') { i = i - 1 }; "
       "if (i > 0) { dir = ARG0[1:i] } }\n";
  s += "data = dir." + single_quoted(name_ + ".dat") + "\n\n";
  s += "set grid\n";
  for (const auto& c : commands_) s += c + "\n";
  std::string plot = "plot ";
  for (std::size_t k = 0; k < elements_.size(); ++k) {
    if (k > 0) plot += ", \\\n     ";
    plot += elements_[k];
  }
  bool first = true;
  for (Format f : options_.formats) {
    const std::string size =
        std::to_string(options_.size.width) + "," + std::to_string(options_.size.height);
    s += "\n";
    if (f == Format::png) {
      s += "set terminal pngcairo size " + size + " noenhanced font " + single_quoted(options_.font) + "\n";
    } else {
      s += "set terminal svg size " + size + " noenhanced font " + single_quoted(options_.font) +
           " background rgb 'white'\n";
    }
    s += "set output dir." + single_quoted(name_ + "." + std::string(extension(f))) + "\n";
    s += first ? plot + "\n" : "replot\n";
    first = false;
  }
  s += "set output\n";
  return Figure{name_, s, data_, options_.formats};
}

}  // namespace pdw::plot
