#pragma once
// `pdw render`'s and `pdw run`'s pictures of a walker (render/walker/walker_video.hpp) on the
// command line: failures as CommandFailed, progress and what was written on the terminal.
#if defined(PDW_HAS_RENDER)

#include "render/walker/walker_video.hpp"

namespace pdw::app {

using render::VideoJob;

// The job's settings and outputs checked before the simulation; CommandFailed (exit code 2)
// naming the option.
void check_video_job(const VideoJob& job);

// Simulates and draws; says on stdout what it wrote.  A filmstrip needs a complete step: a walker
// that falls first is an error (CommandFailed, exit code 1) before anything is drawn.
void make_video(const VideoJob& job);

}  // namespace pdw::app

#endif  // PDW_HAS_RENDER
