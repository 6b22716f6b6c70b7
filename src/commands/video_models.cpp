#if defined(PDW_HAS_RENDER)
#include "commands/video_models.hpp"

#include <stdexcept>

#include "core/number_text.hpp"
#include "io/video_tags.hpp"
#include "models/registry.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {

render::VideoModel ode_walker_video(const std::string& walker_path, const Walker& walker) {
  return {walker.slope, [walker_path, walker](const render::VideoLimits& limits) {
            SimSettings s;
            s.max_steps = limits.max_steps;
            s.max_time = limits.max_time;
            s.scene_interval = limits.frame_interval;
            SimResult r = simulate(walker, s);
            render::VideoWalk w;
            w.frames = std::move(r.scenes);
            for (const GaitEvent& e : r.events) w.events.push_back({e.kind, e.time, e.leg});
            w.outcome = std::string(to_string(r.outcome));
            w.reason = r.reason;
            w.steps = r.steps;
            w.time = r.sim_time;
            r.events.clear();
            r.samples.clear();
            w.tags = [walker_path, walker, r = std::move(r)](const std::string& render) {
              return io::video_tags(walker_path, walker, r, render);
            };
            return w;
          }};
}

render::VideoModel model_video(const std::string& walker_path, std::shared_ptr<const models::Model> model) {
  const double slope = model->slope();
  return {slope, [walker_path, model](const render::VideoLimits& limits) {
            models::SimulationLimits l;
            l.max_steps = limits.max_steps;
            l.max_time = limits.max_time;
            l.frame_interval = limits.frame_interval;
            const models::Trajectory t = model->simulate(l);
            if (t.frames.empty())
              throw std::runtime_error("the " + model->name() + " model drew no frames of its walk" +
                                       (t.reason.empty() ? "" : " (" + t.reason + ")"));
            SceneClip clip = model->scene_clip(t, 1.0 / limits.frame_interval);
            render::VideoWalk w;
            w.frames = std::move(clip.frames);
            w.events = std::move(clip.events);
            w.outcome = t.outcome;
            w.reason = t.reason;
            w.steps = t.steps;
            w.time = t.time;
            io::VideoTags parameters;
            for (const models::Parameter& p : model->parameters()) parameters.emplace_back(p.name, significant_text(p.value, 10));
            const io::VideoGait gait{t.outcome, t.reason, t.steps, t.summary.value("distance", 0.0), t.time};
            const std::string walker = t.summary.contains("walker") ? t.summary["walker"].dump() : "null";
            w.tags = [walker_path, name = model->name(), parameters, walker, gait](const std::string& render) {
              return io::model_video_tags(walker_path, name, parameters, walker, gait, render);
            };
            return w;
          }};
}

render::VideoModel walker_video_model(const WalkerInput& input, const std::string& model_flag, const Note& note) {
  models::OpenOptions options;
  options.model = model_flag;
  options.allow_out_of_range = input.allow_out_of_range;
  std::shared_ptr<const models::Model> model = models::open_walker_file(input.file, options);
  for (const auto& w : model->warnings()) say(note, "warning: " + w);
  // The gene walker keeps the tags its videos always had (genes, push, latch).
  if (const auto genes = model->genes(); genes && model->name() == "ode_walker") return ode_walker_video(input.file, *genes);
  return model_video(input.file, std::move(model));
}

}  // namespace pdw::commands
#endif  // PDW_HAS_RENDER
