#pragma once
// The metadata an MP4 of a walker carries (title, comment and pdw_* tags: the model's parameters
// (a gene walker's genes, slope, gravity, push and latch; any other model's parameters and walker),
// the gait's outcome, steps, distance, time), so a video says what it shows.

#include <string>
#include <utility>
#include <vector>

#include "model/walker.hpp"
#include "sim/simulate.hpp"

namespace pdw::io {

using VideoTags = std::vector<std::pair<std::string, std::string>>;

// `render` describes the encoding ("960x540 fps 30 veryfast crf 23, 900 frames"), stored as pdw_render.
VideoTags video_tags(const std::string& walker_path, const Walker& walker, const SimResult& result,
                     const std::string& render);

// How a walk ended, as every model's video says it.
struct VideoGait {
  std::string outcome, reason;  // sim/outcome.hpp's words
  int steps = 0;
  double distance = 0.0, time = 0.0;
};

// Any model's video: pdw_model its name, one pdw_<name> per parameter (`parameters`: name, value
// as text), pdw_walker the walker as its outputs echo it (compact JSON), then the gait's tags as
// above.
VideoTags model_video_tags(const std::string& walker_path, const std::string& model, const VideoTags& parameters,
                           const std::string& walker_json, const VideoGait& gait, const std::string& render);

}  // namespace pdw::io
