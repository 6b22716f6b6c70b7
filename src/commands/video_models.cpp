#if defined(PDW_HAS_RENDER)
#include "commands/video_models.hpp"

#include "commands/walker_input.hpp"
#include "io/mechanism_file.hpp"
#include "io/video_tags.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {
namespace {

SimSettings sim_settings(const render::VideoLimits& limits) {
  SimSettings s;
  s.max_steps = limits.max_steps;
  s.max_time = limits.max_time;
  s.scene_interval = limits.frame_interval;
  return s;
}

// A legged walker's simulation as a video's walk; `tags` is given the result without its records.
template <class Tags>
render::VideoWalk legged_walk(SimResult r, Tags tags) {
  render::VideoWalk w;
  w.frames = std::move(r.scenes);
  for (const GaitEvent& e : r.events) w.events.push_back({e.kind, e.time, e.leg});
  w.outcome = std::string(to_string(r.outcome));
  w.reason = r.reason;
  w.steps = r.steps;
  w.time = r.sim_time;
  r.events.clear();
  r.samples.clear();
  w.tags = [r = std::move(r), tags](const std::string& render) { return tags(r, render); };
  return w;
}

}  // namespace

render::VideoModel ode_walker_video(const std::string& walker_path, const Walker& walker) {
  return {walker.slope, [walker_path, walker](const render::VideoLimits& limits) {
            return legged_walk(simulate(walker, sim_settings(limits)), [walker_path, walker](const SimResult& r, const std::string& render) {
              return io::video_tags(walker_path, walker, r, render);
            });
          }};
}

render::VideoModel mechanism_video(const std::string& walker_path, const evolve::KneedWalker& walker) {
  return {walker.mechanism.slope, [walker_path, walker](const render::VideoLimits& limits) {
            return legged_walk(evolve::simulate_kneed(walker, sim_settings(limits)),
                               [walker_path, m = walker.mechanism](const SimResult& r, const std::string& render) {
                                 return io::mechanism_video_tags(walker_path, m, r, render);
                               });
          }};
}

render::VideoModel walker_video_model(const WalkerInput& input, const Note& note) {
  if (io::describes_mechanism(input.file))
    return mechanism_video(input.file, io::kneed_walker(read_kneed_walker(input, note)));
  return ode_walker_video(input.file, read_walker(input, note).walker);
}

}  // namespace pdw::commands
#endif  // PDW_HAS_RENDER
