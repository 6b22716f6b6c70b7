#include "render/plot/gnuplot_text.hpp"

#include "core/number_text.hpp"

namespace pdw::plot {

std::string single_quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '\'';
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'') {
      out += "''";
    } else if (u < 0x20 || u == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '\'';
  return out;
}

std::string number(double value) { return shortest_text(value).value_or("NaN"); }

std::string file_stem(std::string_view name) {
  std::string out;
  bool in_run = false;
  for (char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    if (c == '\'') {  // theta' (a rate in the paper's notation) -> theta_prime
      out += in_run ? "prime" : "_prime";
      in_run = false;
    } else if (keep) {
      out += c;
      in_run = false;
    } else if (!in_run) {
      out += '_';
      in_run = true;
    }
  }
  if (out.size() > file_stem_max) out.resize(file_stem_max);
  return out.empty() ? "_" : out;
}

}  // namespace pdw::plot
