#pragma once
// The metadata an MP4 of a walker carries (title, comment and pdw_* tags: the model's parameters
// (a gene walker's genes, push and latch; a mechanism's "mechanism" object), slope, gravity, the
// gait's outcome, steps, distance, time), so a video says what it shows.

#include <string>
#include <utility>
#include <vector>

#include "kneed/mechanism.hpp"
#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::io {

using VideoTags = std::vector<std::pair<std::string, std::string>>;

// `render` describes the encoding ("960x540 fps 30 veryfast crf 23, 900 frames"), stored as pdw_render.
VideoTags video_tags(const std::string& walker_path, const Walker& walker, const SimResult& result,
                     const std::string& render);

// A mechanism file's walker drawn by the exact model: pdw_model "mechanism", pdw_mechanism its
// "mechanism" object as compact JSON, pdw_slope, pdw_gravity, then the gait's tags as above.
VideoTags mechanism_video_tags(const std::string& walker_path, const kneed::Mechanism& mechanism, const SimResult& result,
                               const std::string& render);

}  // namespace pdw::io
