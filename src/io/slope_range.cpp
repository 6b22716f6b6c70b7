#include "io/slope_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace pdw::io {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t at; (at = s.find(separator)) != std::string_view::npos; s.remove_prefix(at + 1))
    parts.push_back(trim(s.substr(0, at)));
  parts.push_back(trim(s));
  return parts;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw SlopeRangeError("'" + std::string(text_) + "': " + what + " (forms: A:B:STEP, A:B:nN, G, G1,G2,...)");
  }

  double number(std::string_view field, const char* name) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty()) fail(std::string("the ") + name + " is empty");
    if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(v))
      fail(std::string("the ") + name + " '" + std::string(field) + "' is not a finite number");
    // from_chars gives 1e-320 as a subnormal (or result_out_of_range for 1e-400, refused above);
    // a slope or a step that small is lost to rounding in the first sum it enters.
    if (v != 0.0 && !std::isnormal(v))
      fail(std::string("the ") + name + " '" + std::string(field) + "' is smaller than 2.2e-308, the least a double holds in full");
    return v;
  }

  std::size_t count(std::string_view field) const {
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), n);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size())
      fail("the count 'n" + std::string(field) + "' is not a whole number");
    return n;
  }

 private:
  std::string_view text_;
};

// A + i STEP to 12 significant digits, so 0.009 + 201 x 5e-5 is 0.01905, not 0.019049999999999997.
double tidy(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return std::strtod(text, nullptr);
}

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

SlopeRange parse_slope_range(std::string_view text, std::size_t max_slopes, RangeNouns nouns) {
  const std::string one(nouns.one), many(nouns.many);
  const Parser p(text);
  SlopeRange r;
  r.spec = std::string(text);
  const std::string_view body = trim(text);
  if (body.empty()) p.fail("no " + many + " given");
  const auto too_many = [&](double n) {
    if (n > static_cast<double>(max_slopes))
      p.fail("gives " + str(n) + " " + many + ", more than the limit of " + std::to_string(max_slopes) +
             ": use a larger STEP or a shorter range");
  };

  if (body.find(':') != std::string_view::npos) {
    const auto parts = split(body, ':');
    if (parts.size() != 3) p.fail("a range needs three fields A:B:STEP, found " + std::to_string(parts.size()));
    const double a = p.number(parts[0], "start A"), b = p.number(parts[1], "end B");
    if (b < a) {
      std::string hint;
      if (!parts[2].empty() && parts[2][0] != 'n') {
        const double third = p.number(parts[2], "step");
        if (third > a && b > 0) hint = "; written as start:step:end? then use " + str(a) + ":" + str(third) + ":" + str(b);
      }
      p.fail("the end B = " + str(b) + " is below the start A = " + str(a) + ", expected A <= B" + hint);
    }
    if (!parts[2].empty() && parts[2][0] == 'n') {
      const std::size_t n = p.count(parts[2].substr(1));
      if (n < 1) p.fail("the count must be at least 1");
      if (n > 1 && a == b) p.fail("n" + std::to_string(n) + " " + many + " between equal ends A = B = " + str(a));
      too_many(static_cast<double>(n));
      for (std::size_t i = 0; i < n; ++i)
        r.slopes.push_back(n == 1 ? a : tidy(a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1)));
      if (n > 1) r.slopes.back() = b;
      r.step = n > 1 ? (b - a) / static_cast<double>(n - 1) : 0.0;
      return r;
    }
    const double step = p.number(parts[2], "step STEP");
    if (!(step > 0.0)) p.fail("the step STEP = " + str(step) + " must be > 0");
    const double intervals = (b - a) / step;
    too_many(std::floor(intervals * (1.0 + 1e-12) + 1e-9) + 1.0);
    if (step < 1e-9 * std::max(std::abs(a), std::abs(b)))
      p.fail("the step STEP = " + str(step) + " is below 1e-9 of the " + many + " themselves: they would not differ");
    const auto n = static_cast<std::size_t>(std::floor(intervals * (1.0 + 1e-12) + 1e-9)) + 1;
    for (std::size_t i = 0; i < n; ++i) r.slopes.push_back(std::min(b, tidy(a + step * static_cast<double>(i))));
    r.step = step;
    return r;
  }

  const auto parts = split(body, ',');
  too_many(static_cast<double>(parts.size()));
  for (const auto& part : parts) {
    const double g = p.number(part, one.c_str());
    if (!r.slopes.empty() && !(g > r.slopes.back()))
      p.fail("the list must ascend strictly, but " + str(g) + " follows " + str(r.slopes.back()));
    r.slopes.push_back(g);
  }
  r.step = 0.0;
  for (std::size_t i = 1; i < r.slopes.size(); ++i) {
    const double gap = tidy(r.slopes[i] - r.slopes[i - 1]);
    r.step = i == 1 ? gap : std::min(r.step, gap);
  }
  return r;
}

}  // namespace pdw::io
