#if defined(PDW_HAS_RENDER)
#include "commands/video_models.hpp"

#include "commands/walker_input.hpp"
#include "io/mechanism_file.hpp"
#include "io/video_tags.hpp"
#include "sim/simulate.hpp"

namespace pdw::commands {

render::VideoModel ode_walker_video(const std::string& walker_path, const Walker& walker) {
  return {walker.slope, [walker](const SimSettings& s) { return simulate(walker, s); },
          [walker_path, walker](const SimResult& r, const std::string& render) {
            return io::video_tags(walker_path, walker, r, render);
          }};
}

render::VideoModel mechanism_video(const std::string& walker_path, const evolve::KneedWalker& walker) {
  return {walker.mechanism.slope, [walker](const SimSettings& s) { return evolve::simulate_kneed(walker, s); },
          [walker_path, mechanism = walker.mechanism](const SimResult& r, const std::string& render) {
            return io::mechanism_video_tags(walker_path, mechanism, r, render);
          }};
}

render::VideoModel walker_video_model(const WalkerInput& input, const Note& note) {
  if (io::describes_mechanism(input.file))
    return mechanism_video(input.file, io::kneed_walker(read_kneed_walker(input, note)));
  return ode_walker_video(input.file, read_walker(input, note).walker);
}

}  // namespace pdw::commands
#endif  // PDW_HAS_RENDER
