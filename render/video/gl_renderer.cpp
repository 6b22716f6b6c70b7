// The OSMesa renderer: GLSL 3.30 core, per-pixel (Blinn-Phong) lighting, a striped slope plane with
// fog toward the horizon, an optional planar drop shadow and optional MSAA.  Shapes arrive as
// world-frame boxes and spheres; nothing here knows the physics.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "render/video/frame_renderer.hpp"
#include "render/video/meshes.hpp"
#include "render/video/osmesa_context.hpp"
#include "render/video/palette.hpp"

namespace pdw::render {
namespace {

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_proj * w;
}
)";

// Two programs, not one with a mode switch: llvmpipe runs both sides of a branch under a mask, so
// a shared shader made every ground pixel pay for the body lighting too.
const char* const kBodyShader = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
out vec4 o_colour;
uniform vec3 u_colour;
uniform vec3 u_light;
uniform vec3 u_eye;
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, u_light), 0.0);
  float spec = pow(max(dot(n, normalize(u_light + v)), 0.0), 48.0);
  o_colour = vec4(clamp(u_colour * (0.32 + 0.68 * diffuse) + vec3(0.22 * spec), 0.0, 1.0), 1.0);
}
)";

// The ground, lit by u_lit (the plane's diffuse term, or ambient only where in shadow).  Stripe
// coordinates and the fog coordinate (eye depth scaled to 0 at the fog's start and 1 at its end)
// are affine in the world position, so the vertex shader computes them and perspective-correct
// interpolation keeps them exact per pixel; the fragment shader only antialiases the stripes and
// clamps the fog (llvmpipe spends most of a frame here; the fog's division moved to the vertices
// took ~2 % off a 720p frame's render CPU, docs/results/benchmarks.md).
const char* const kGroundVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat4 u_view;
uniform float u_stripe;
uniform float u_fog_start;
uniform float u_fog_length;
out vec2 v_stripe;
out float v_fog;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  // x: half a stripe period along the slope; y: lines along the slope every two stripes.
  v_stripe = vec2(0.5 * w.y / u_stripe, 0.5 * w.x / u_stripe + 0.5);
  v_fog = (-(u_view * w).z - u_fog_start) / u_fog_length;
  gl_Position = u_view_proj * w;
}
)";

const char* const kGroundShader = R"(#version 330 core
in vec2 v_stripe;
in float v_fog;
out vec4 o_colour;
uniform float u_lit;
uniform vec3 u_ground_a;
uniform vec3 u_ground_b;
uniform vec3 u_background;
void main() {
  float tri = abs(fract(v_stripe.x) * 2.0 - 1.0);
  float a = clamp((tri - 0.5) / max(2.0 * fwidth(tri), 1e-4) + 0.5, 0.0, 1.0);
  vec3 c = mix(u_ground_a, u_ground_b, a);
  float lx = abs(fract(v_stripe.y) - 0.5);
  float line = 1.0 - clamp(lx / max(1.5 * fwidth(v_stripe.y), 1e-4), 0.0, 1.0);
  c *= (1.0 - 0.18 * line) * u_lit;
  float fog = clamp(v_fog, 0.0, 1.0);
  o_colour = vec4(mix(c, u_background, fog), 1.0);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GLSL compile failed: ") + log);
  }
  return s;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

GpuMesh upload(const Mesh& m) {
  GpuMesh g;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertices.size() * sizeof(float)), m.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(1);
  g.count = GLsizei(m.indices.size());
  return g;
}

class GlRenderer final : public FrameRenderer {
 public:
  GlRenderer(int w, int h, const RenderSettings& s) : context_(w, h), settings_(s) {
    body_ = make_program(kVertexShader, kBodyShader);
    ground_ = make_program(kGroundVertexShader, kGroundShader);
    glUseProgram(ground_.id);
    glUniform3fv(ground_.ground_a, 1, ground_colour_a.data());
    glUniform3fv(ground_.ground_b, 1, ground_colour_b.data());
    glUniform3fv(ground_.background, 1, background_colour.data());
    box_ = upload(unit_box());
    sphere_ = upload(unit_sphere(32, 16));
    square_ = upload(unit_square());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    if (s.msaa_samples > 0) make_msaa_target(w, h, s.msaa_samples);
  }

  ~GlRenderer() override {
    context_.make_current(nullptr);
    for (auto* g : {&box_, &sphere_, &square_}) {
      glDeleteVertexArrays(1, &g->vao);
      glDeleteBuffers(1, &g->vbo);
      glDeleteBuffers(1, &g->ebo);
    }
    if (fbo_) {
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(2, rbo_);
    }
    glDeleteProgram(body_.id);
    glDeleteProgram(ground_.id);
  }

  int width() const override { return context_.width(); }
  int height() const override { return context_.height(); }

  void render(const SceneSnapshot& snap, double slope, const Camera& cam, std::uint8_t* rgba) override {
    context_.make_current(rgba);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width(), height());
    glClearColor(background_colour[0], background_colour[1], background_colour[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const Eigen::Matrix4f view_proj =
        (projection_matrix(cam, double(width()) / height()) * view_matrix(cam)).cast<float>();
    // Light from above, on the camera's side and a little uphill, in the picture's frame.
    const Eigen::Vector3d light =
        (1.0 * picture_up(slope) + 0.55 * Eigen::Vector3d::UnitX() - 0.35 * picture_right(slope)).normalized();
    const Eigen::Vector3f lf = light.cast<float>(), eye = cam.eye.cast<float>();
    const double d = (cam.eye - cam.target).norm();
    glUseProgram(body_.id);
    glUniformMatrix4fv(body_.view_proj, 1, GL_FALSE, view_proj.data());
    glUniform3fv(body_.light, 1, lf.data());
    glUniform3fv(body_.eye, 1, eye.data());
    // The simulation may put both legs on the same hinge position, so their boxes can share faces:
    // leg 1 is pulled a hair toward the camera so the overlap shows one leg, not a z-fight.
    // Closed meshes: back faces are never seen (and, offset with their leg, could win the depth test).
    glEnable(GL_CULL_FACE);
    for (const auto& shape : snap.shapes) {
      if (shape.leg == 1) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -4.0f);
      }
      draw_shape(body_, shape, Eigen::Matrix4d::Identity());
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glDisable(GL_CULL_FACE);

    // The ground after the walker: the depth test then rejects the ground under it before its
    // shader runs (llvmpipe tests depth early), and the ground is most of what a frame costs.
    glUseProgram(ground_.id);
    const Eigen::Matrix4f view = view_matrix(cam).cast<float>();
    glUniformMatrix4fv(ground_.view_proj, 1, GL_FALSE, view_proj.data());
    glUniformMatrix4fv(ground_.view, 1, GL_FALSE, view.data());
    glUniform1f(ground_.stripe, float(0.25 * cam.scale));
    glUniform1f(ground_.fog_start, float(2.0 * d));
    glUniform1f(ground_.fog_length, float(10.0 * d));
    glUniform1f(ground_.lit, float(0.45 + 0.55 * std::max(light.z(), 0.0)));
    draw_ground(cam, d);
    if (settings_.shadow) {
      glUniform1f(ground_.lit, 0.45f);
      draw_shadows(snap, light, cam.scale);
    }

    if (fbo_) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, width(), height(), 0, 0, width(), height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glFinish();
  }

 private:
  void draw_mesh(const GpuMesh& g) {
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
  }

  struct Program {
    GLuint id = 0;
    GLint model = -1, normal_matrix = -1, view_proj = -1, view = -1, colour = -1, light = -1, eye = -1, lit = -1,
          ground_a = -1, ground_b = -1, background = -1, stripe = -1, fog_start = -1, fog_length = -1;
  };

  static Program make_program(const char* vertex_source, const char* fragment_source) {
    Program p;
    p.id = glCreateProgram();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source), fs = compile(GL_FRAGMENT_SHADER, fragment_source);
    glAttachShader(p.id, vs);
    glAttachShader(p.id, fs);
    glLinkProgram(p.id);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("GLSL link failed");
    // Uniforms a program does not use come back as -1, which GL ignores.
    const std::pair<GLint*, const char*> names[] = {
        {&p.model, "u_model"},       {&p.normal_matrix, "u_normal_matrix"}, {&p.view_proj, "u_view_proj"}, {&p.view, "u_view"},
        {&p.colour, "u_colour"},     {&p.light, "u_light"},                 {&p.eye, "u_eye"},
        {&p.lit, "u_lit"},           {&p.ground_a, "u_ground_a"},           {&p.ground_b, "u_ground_b"},
        {&p.background, "u_background"}, {&p.stripe, "u_stripe"},           {&p.fog_start, "u_fog_start"},
        {&p.fog_length, "u_fog_length"}};
    for (const auto& [where, name] : names) *where = glGetUniformLocation(p.id, name);
    return p;
  }

  static void set_model(const Program& p, const Eigen::Matrix4d& model, const Eigen::Matrix3d& normal) {
    const Eigen::Matrix4f m = model.cast<float>();
    const Eigen::Matrix3f n = normal.cast<float>();
    glUniformMatrix4fv(p.model, 1, GL_FALSE, m.data());
    glUniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, n.data());
  }

  void draw_ground(const Camera& cam, double d) {
    // A rectangle of z = 0 from well behind the walker to just short of the camera.
    const double x0 = cam.target.x() - 12.0 * d, x1 = cam.target.x() + 0.8 * d;
    const double y0 = cam.target.y() - 14.0 * d, y1 = cam.target.y() + 14.0 * d;
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    model(0, 0) = x1 - x0;
    model(1, 1) = y1 - y0;
    model(0, 3) = x0;
    model(1, 3) = y0;
    set_model(ground_, model, Eigen::Matrix3d::Identity());
    draw_mesh(square_);
  }

  void draw_shadows(const SceneSnapshot& snap, const Eigen::Vector3d& light, double scale) {
    // Project every shape along the light onto a sliver above z = 0; drawn opaque in the shaded
    // ground colour, so overlapping shadow triangles do not darken twice.
    Eigen::Matrix4d flatten = Eigen::Matrix4d::Identity();
    flatten(0, 2) = -light.x() / light.z();
    flatten(1, 2) = -light.y() / light.z();
    flatten(2, 2) = 0.0;
    flatten(2, 3) = 1e-3 * scale;
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    for (const auto& shape : snap.shapes) draw_shape(ground_, shape, flatten);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  void draw_shape(const Program& program, const ShapeSnapshot& shape, const Eigen::Matrix4d& pre) {
    Eigen::Vector3d size = shape.size;
    if (shape.kind == ShapeKind::sphere) size = Eigen::Vector3d::Constant(shape.size.x());
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    model.block<3, 3>(0, 0) = shape.rotation * size.asDiagonal();
    model.block<3, 1>(0, 3) = shape.position;
    const Eigen::Matrix3d normal = shape.rotation * size.cwiseInverse().asDiagonal();
    set_model(program, pre * model, normal);
    const Rgb c = part_colour(shape.leg, shape.part);
    glUniform3fv(program.colour, 1, c.data());
    draw_mesh(shape.kind == ShapeKind::sphere ? sphere_ : box_);
  }

  void make_msaa_target(int w, int h, int samples) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(2, rbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rbo_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OSMesa: " + std::to_string(samples) + "x MSAA framebuffer is not complete");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  OsmesaContext context_;
  RenderSettings settings_;
  Program body_, ground_;
  GpuMesh box_, sphere_, square_;
  GLuint fbo_ = 0, rbo_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<FrameRenderer> make_frame_renderer(int width, int height, const RenderSettings& settings) {
  return std::make_unique<GlRenderer>(width, height, settings);
}
bool renderer_draws() { return true; }

}  // namespace pdw::render
