#include "analysis/trajectory_sections.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/field_error.hpp"
#include "core/number_text.hpp"

namespace pdw::analysis {
namespace {

[[noreturn]] void bad_event(const std::string& text, const std::string& why) {
  throw FieldError(field("event") + " '" + text + "': " + why +
                              " (expected \"COLUMN crosses VALUE [up|down]\" or \"COLUMN switches [up|down]\")");
}

bool fires(double before, double after, const SectionEvent& e) {
  if (e.kind == SectionEvent::Kind::switches)
    return e.direction > 0 ? after > before : e.direction < 0 ? after < before : after != before;
  const double a = before - e.value, b = after - e.value;
  const bool up = a < 0 && b >= 0, down = a > 0 && b <= 0;
  return e.direction > 0 ? up : e.direction < 0 ? down : up || down;
}

}  // namespace

std::string SectionEvent::text() const {
  std::string t = column + (kind == Kind::crosses ? " crosses " + exact_text(value) : std::string(" switches"));
  if (direction != 0) t += direction > 0 ? " up" : " down";
  return t;
}

SectionEvent parse_section_event(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.size() < 2) bad_event(text, "too few words");
  SectionEvent e;
  e.column = words[0];
  std::size_t next = 2;
  if (words[1] == "crosses") {
    e.kind = SectionEvent::Kind::crosses;
    if (words.size() < 3) bad_event(text, "no VALUE after 'crosses'");
    std::size_t used = 0;
    try {
      e.value = std::stod(words[2], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != words[2].size() || !std::isfinite(e.value)) bad_event(text, "'" + words[2] + "' is not a finite number");
    next = 3;
  } else if (words[1] == "switches") {
    e.kind = SectionEvent::Kind::switches;
  } else {
    bad_event(text, "'" + words[1] + "' is neither 'crosses' nor 'switches'");
  }
  if (words.size() > next) {
    if (words[next] == "up") e.direction = 1;
    else if (words[next] == "down") e.direction = -1;
    else bad_event(text, "'" + words[next] + "' is neither 'up' nor 'down'");
    ++next;
  }
  if (words.size() > next) bad_event(text, "unexpected '" + words[next] + "'");
  return e;
}

EventSections find_events(const DataTable& t, const SectionEvent& e, const std::vector<int>& columns) {
  const int c = t.column(e.column);
  if (c < 0) state_columns(t, {e.column});  // throws naming the columns there are
  const int tc = t.time_column();
  EventSections out;
  for (std::size_t r = 0; r + 1 < t.rows(); ++r) {
    if (!fires(t.at(r, c), t.at(r + 1, c), e)) continue;
    // A crossing at the fraction alpha of the way from row r to r + 1; a switch at row r + 1.
    const double alpha = e.kind == SectionEvent::Kind::crosses ? (e.value - t.at(r, c)) / (t.at(r + 1, c) - t.at(r, c)) : 1.0;
    // At alpha 1 the sample itself: x + 1 (y - x) can differ from y in the last bit.
    auto at = [&](int column) {
      return alpha == 1.0 ? t.at(r + 1, column) : t.at(r, column) + alpha * (t.at(r + 1, column) - t.at(r, column));
    };
    out.times.push_back(tc >= 0 ? at(tc) : static_cast<double>(r) + alpha);
    std::vector<double> state;
    for (int k : columns) state.push_back(at(k));
    out.states.push_back(std::move(state));
  }
  return out;
}

GaitSeries sections_from_trajectory(const DataTable& t, const SectionEvent& e, const std::vector<std::string>& names) {
  const std::vector<int> use = state_columns(t, names, {e.column});
  check_analysable(t, use);
  const auto events = find_events(t, e, use);
  if (events.times.empty()) {
    const int c = t.column(e.column);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      lo = std::min(lo, t.at(r, c));
      hi = std::max(hi, t.at(r, c));
    }
    throw std::invalid_argument((t.source.empty() ? std::string("trajectory") : t.source) + ": the event '" + e.text() +
                                "' never fires in " + std::to_string(t.rows()) + " samples ('" + e.column +
                                "' ranges over [" + significant_text(lo, 6) + ", " + significant_text(hi, 6) + "])");
  }
  std::vector<std::string> coordinates;
  for (int k : use) coordinates.push_back(t.columns[k]);
  std::vector<Eigen::VectorXd> sections;
  for (const auto& state : events.states)
    sections.emplace_back(Eigen::Map<const Eigen::VectorXd>(state.data(), static_cast<Eigen::Index>(state.size())));
  return measured_series(std::move(coordinates), std::move(sections), events.times);
}

}  // namespace pdw::analysis
