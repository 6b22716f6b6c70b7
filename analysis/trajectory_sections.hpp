#pragma once
// Poincare sections of a sampled trajectory (another simulator's, a robot's), taken where an event
// fires: a column crossing a value ("hip_angle crosses 0 up", by linear interpolation between the
// two samples around the crossing, time and state alike), or a contact column switching
// ("contact0 switches up": the section is the first sample after the switch, since a contact flag
// says nothing of where between samples it changed).  The event column itself is left out of the
// section (at a crossing it holds the crossing value).

#include <string>
#include <vector>

#include "analysis/data_table.hpp"
#include "analysis/gait_series.hpp"

namespace pdw::analysis {

struct SectionEvent {
  enum class Kind { crosses, switches };
  std::string column;
  Kind kind = Kind::crosses;
  double value = 0.0;  // crosses
  int direction = 0;   // +1 up, -1 down, 0 either
  std::string text() const;  // as parsed
};

// "COLUMN crosses VALUE [up|down]" or "COLUMN switches [up|down]"; throws std::invalid_argument
// saying what was expected.
SectionEvent parse_section_event(const std::string& text);

// The rows' times of the events (interpolated for a crossing); throws when the column is missing.
struct EventSections {
  std::vector<double> times;
  std::vector<std::vector<double>> states;  // one per event, the columns of `columns`
};
EventSections find_events(const DataTable& trajectory, const SectionEvent& event, const std::vector<int>& columns);

// The GaitSeries of the sections (heel-strike times the event times; coordinates `columns`, or
// all but time and the event column).  Checks the trajectory (check_analysable); throws when the
// event never fires, naming the event and the column's range.
GaitSeries sections_from_trajectory(const DataTable& trajectory, const SectionEvent& event,
                                    const std::vector<std::string>& columns = {});

}  // namespace pdw::analysis
