// pdw.frames: a walker's walk drawn into memory, for a notebook: the model's own trajectory and
// scene clip (models::Model::simulate with frame_interval = 1 / fps, Model::scene_clip), each frame
// drawn as `pdw render` draws it (render::draw_clip_frame), as one uint8 array N x H x W x 3.  Any
// model whose trajectory has frames (every one but the simplest walker); blank frames in a build
// without OSMesa (pdw.renderer_draws is False there).  fps 25 by default, not pdw render's 30: the ODE
// walker takes its frames at multiples of its time step (0.001), and scene_clip refuses frames that
// are not 1 / fps apart, which 1/30 is not.
#if defined(PDW_HAS_RENDER)
#include "bindings.hpp"
#include "core/pixel_size.hpp"
#include "render/video/clip_frame.hpp"
#include "render/video/frame_renderer.hpp"

namespace pdw::python {
namespace {

py::array_t<std::uint8_t> frames(const Walker& walker, const py::object& seconds, const py::object& steps, const py::object& fps,
                                 const std::string& size, const std::string& camera, bool shadow, bool overlay) {
  render::RenderSettings settings;
  const auto pixels = parse_pixel_size(size);
  if (!pixels) throw py::value_error("size " + size + ": expected WIDTHxHEIGHT, e.g. 320x240");
  settings.width = pixels->width;
  settings.height = pixels->height;
  settings.fps = checked_number(fps, "fps", 1, 240, "frames per time unit");
  if (camera == "fixed") settings.camera.mode = render::CameraMode::fixed;
  else if (camera != "follow") throw py::value_error("camera " + camera + ": expected follow or fixed");
  settings.shadow = shadow;
  settings.overlay = overlay;
  try {
    render::validate(settings);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  models::SimulationLimits limits{.max_steps = steps.is_none() ? 0 : checked_integer(steps, "steps", 1, 10000000, "steps"),
                                  .max_time = checked_number(seconds, "seconds", 1e-3, 1e6, "time units"),
                                  .frame_interval = 1.0 / settings.fps};
  SceneClip clip;
  std::vector<std::uint8_t> rgba;
  std::size_t count = 0;
  {
    py::gil_scoped_release released;
    const models::Trajectory walk = walker.model().simulate(limits);
    if (walk.frames.empty())
      throw py::value_error("walker: a " + walker.model().name() + " walker's trajectory has no frames to draw");
    clip = walker.model().scene_clip(walk, settings.fps);
    count = clip.frames.size();
  }
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(settings.height),
                                 static_cast<py::ssize_t>(settings.width), py::ssize_t{3}});
  std::uint8_t* to = out.mutable_data();
  {
    py::gil_scoped_release released;
    const auto renderer = render::make_frame_renderer(settings.width, settings.height, settings);
    const std::size_t pixels_per_frame = static_cast<std::size_t>(settings.width) * settings.height;
    rgba.resize(pixels_per_frame * 4);
    for (std::size_t i = 0; i < count; ++i) {
      check_signals();
      render::draw_clip_frame(*renderer, clip, i, settings, rgba.data());
      for (std::size_t p = 0; p < pixels_per_frame; ++p, to += 3) std::copy_n(rgba.data() + 4 * p, 3, to);
    }
  }
  return out;
}

}  // namespace

void bind_frames(py::module_& m) {
  m.def("frames", &frames, py::arg("walker"), py::kw_only(), py::arg("seconds") = 2.0, py::arg("steps") = py::none(),
        py::arg("fps") = 25.0, py::arg("size") = "320x240", py::arg("camera") = "follow", py::arg("shadow") = true,
        py::arg("overlay") = true, "The walk drawn as pdw render draws it: uint8 frames, N x H x W x 3 (RGB)");
  m.attr("renderer_draws") = render::renderer_draws();
}

}  // namespace pdw::python
#endif  // PDW_HAS_RENDER
