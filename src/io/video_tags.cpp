#include "io/video_tags.hpp"

#include <filesystem>
#include <sstream>

#include "core/number_text.hpp"
#include "core/printable_text.hpp"

namespace pdw::io {
namespace {

// Ten significant digits: enough to tell walkers apart, short enough to read in a player.
std::string tag_number(double v) { return significant_text(v, 10); }

// The tags every walker's video has, around its model's: title, the model's `parameters`, the
// gait, the encoding, and a comment that says the model as `summary`.
VideoTags gait_video_tags(const std::string& walker_path, const VideoTags& parameters, const std::string& summary,
                          const VideoGait& r, const std::string& render) {
  VideoTags tags;
  // Names reach every player as typed: control characters escaped (core/printable_text.hpp).
  auto tag = [&](const std::string& k, const std::string& v) { tags.emplace_back(k, escape_controls(v)); };
  // The walker by its file name only: a path would tell whoever gets the video where it was made.
  const std::string walker_name = std::filesystem::path(walker_path).filename().string();
  tag("title", "pdw gait: " + walker_name);
  for (const auto& [k, v] : parameters) tag(k, v);
  tag("pdw_outcome", r.outcome);
  tag("pdw_steps", std::to_string(r.steps));
  tag("pdw_distance", tag_number(r.distance));
  tag("pdw_sim_time", tag_number(r.time));
  tag("pdw_render", render);
  std::ostringstream comment;
  comment << "pdw walker " << walker_name << ": " << summary << "; gait: " << r.outcome << ", " << r.steps
          << " steps, distance " << tag_number(r.distance) << " in " << tag_number(r.time) << " time units"
          << (r.reason.empty() ? "" : " (" + r.reason + ")");
  tag("comment", comment.str());
  return tags;
}

}  // namespace

VideoTags video_tags(const std::string& walker_path, const Walker& w, const SimResult& r, const std::string& render) {
  VideoTags parameters;
  auto tag = [&](const std::string& k, const std::string& v) { parameters.emplace_back(k, v); };
  std::ostringstream genes;
  const auto values = to_array(w.genes);
  for (std::size_t i = 0; i < gene_count; ++i) {
    genes << (i ? " " : "") << gene_table[i].name << "=" << tag_number(values[i]);
    tag("pdw_gene_" + std::string(gene_table[i].name), tag_number(values[i]));
  }
  tag("pdw_slope", tag_number(w.slope));
  tag("pdw_gravity", tag_number(w.gravity));
  tag("pdw_initial_push", tag_number(w.options.initial_push));
  tag("pdw_stance_knee_latch", w.options.stance_knee_latch ? "true" : "false");
  const VideoGait gait{std::string(to_string(r.outcome)), r.reason, r.steps, r.distance, r.sim_time};
  return gait_video_tags(walker_path, parameters, genes.str() + " slope=" + tag_number(w.slope), gait, render);
}

VideoTags model_video_tags(const std::string& walker_path, const std::string& model, const VideoTags& parameters,
                           const std::string& walker_json, const VideoGait& gait, const std::string& render) {
  VideoTags tags{{"pdw_model", model}};
  std::string summary = model;
  for (const auto& [name, value] : parameters) {
    tags.emplace_back("pdw_" + name, value);
    summary += " " + name + "=" + value;
  }
  tags.emplace_back("pdw_walker", walker_json);
  return gait_video_tags(walker_path, tags, summary, gait, render);
}

}  // namespace pdw::io
