#if defined(PDW_HAS_RENDER)
#include "app/walker_video.hpp"

#include <memory>

#include "app/command_registry.hpp"
#include "app/terminal.hpp"

namespace pdw::app {
namespace {

// Progress on a terminal: one line rewritten in place, every 5 frames; in a log, a plain line
// every tenth of the clip.
render::FrameProgress progress_printer(const std::string& what) {
  auto out = std::make_shared<Progress>();
  auto last_tenth = std::make_shared<long>(-1);
  return [out, what, last_tenth](long done, long total) {
    const long tenth = done * 10 / total;
    if (out->on_terminal() ? (done % 5 == 0 || done == total) : tenth != *last_tenth) {
      *last_tenth = tenth;
      out->update(what + ": frame " + std::to_string(done) + "/" + std::to_string(total));
    }
    if (done == total) out->done();
  };
}

}  // namespace

void check_video_job(const VideoJob& job) {
  try {
    render::check_video_job(job);
  } catch (const render::VideoJobError& e) {
    throw CommandFailed(e.what(), 2);
  }
}

void make_video(const VideoJob& job) {
  try {
    render::make_video(job, progress_printer, std::cout, std::cerr);
  } catch (const render::NoCompleteStep& e) {
    throw CommandFailed(e.what(), 1);
  }
}

}  // namespace pdw::app
#endif  // PDW_HAS_RENDER
