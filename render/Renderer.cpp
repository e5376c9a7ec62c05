#include "render/Renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tumble::render {
namespace {

// A full-screen triangle; the fragment shader classifies each pixel by its radius in the
// front-panel plane: inside the drum, on the rim ring, or outside.
const char* kBackgroundVs = R"(#version 450 core
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
})";
const char* kBackgroundFs = R"(#version 450 core
uniform vec2 u_axis_gl;   // drum axis in GL window coordinates, px (y up)
uniform float u_ppm;      // px/mm
uniform float u_radius;   // inner drum radius, mm
uniform float u_rim;      // rim ring width, mm
uniform vec3 u_inside, u_rim_colour, u_outside;
out vec4 o_colour;
void main() {
  float r = length((gl_FragCoord.xy - u_axis_gl) / u_ppm);
  vec3 c = r < u_radius ? u_inside : (r < u_radius + u_rim ? u_rim_colour : u_outside);
  o_colour = vec4(c, 1.0);
})";

// One instanced quad per bead. a_sphere: centre (mm, drum frame) and radius (mm); a_colour:
// sRGB in 0..1 and a brightness factor.
const char* kBeadVs = R"(#version 450 core
layout(location = 0) in vec4 a_sphere;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_axis_gl;
uniform vec2 u_size;        // image size, px
uniform float u_ppm;
uniform float u_half_depth; // mm, front panel at z = +u_half_depth
uniform float u_lens;       // lens to front panel, mm; <= 0: orthographic
out vec2 v_uv;              // position in the bead's disc, units of its projected radius
out vec3 v_colour;
flat out float v_behind;    // depth of the bead centre behind the front panel, mm
flat out float v_radius;    // mm
flat out float v_radius_px;
const vec2 kCorner[4] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(1, 1));
void main() {
  float behind = u_half_depth - a_sphere.z;
  float s = u_lens > 0.0 ? u_lens / (u_lens + behind) : 1.0;
  vec2 centre = u_axis_gl + a_sphere.xy * (u_ppm * s);
  float rp = max(a_sphere.w * u_ppm * s, 1e-3);
  float half_side = rp + 1.0;           // one pixel of slack for the smoothed edge
  vec2 k = kCorner[gl_VertexID];
  v_uv = k * (half_side / rp);
  v_colour = a_colour.rgb * a_colour.a;
  v_behind = behind;
  v_radius = a_sphere.w;
  v_radius_px = rp;
  gl_Position = vec4((centre + k * half_side) / u_size * 2.0 - 1.0, 0.0, 1.0);
})";
const char* kBeadFs = R"(#version 450 core
in vec2 v_uv;
in vec3 v_colour;
flat in float v_behind;
flat in float v_radius;
flat in float v_radius_px;
uniform vec3 u_light;       // unit vector towards the light, view frame, z towards the camera
uniform float u_ambient;
uniform float u_specular;
uniform float u_depth_near; // mm behind the front panel mapped to depth 0
uniform float u_depth_span; // mm mapped to depth 0..1
out vec4 o_colour;
void main() {
  float d2 = dot(v_uv, v_uv);
  float d = sqrt(d2);
  float coverage = clamp((1.0 - d) * v_radius_px + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float nz = sqrt(max(1.0 - d2, 0.0));
  vec3 n = vec3(v_uv * min(1.0, 1.0 / max(d, 1e-6)), nz);
  // Diffuse term normalised so that the face turned to the camera (the bead centre) shows the
  // class colour exactly; faces towards the light saturate, faces away fall to u_ambient.
  float diffuse = max(dot(n, u_light), 0.0) / u_light.z;
  float brightness = u_ambient + (1.0 - u_ambient) * diffuse;
  vec3 h = normalize(u_light + vec3(0.0, 0.0, 1.0));
  float highlight = u_specular * pow(max(dot(n, h), 0.0), 48.0);
  o_colour = vec4(v_colour * brightness + vec3(highlight), coverage);
  gl_FragDepth = clamp((v_behind - nz * v_radius - u_depth_near) / u_depth_span, 0.0, 1.0);
})";

// Baffles: flat quads in mm of the front-panel plane.
const char* kFlatVs = R"(#version 450 core
layout(location = 0) in vec2 a_mm;
uniform vec2 u_axis_gl;
uniform vec2 u_size;
uniform float u_ppm;
void main() {
  gl_Position = vec4((u_axis_gl + a_mm * u_ppm) / u_size * 2.0 - 1.0, 0.0, 1.0);
})";
const char* kFlatFs = R"(#version 450 core
uniform vec3 u_colour;
out vec4 o_colour;
void main() { o_colour = vec4(u_colour, 1.0); })";

GLuint compile(GLenum type, const char* src) {
  const GLuint sh = glCreateShader(type);
  glShaderSource(sh, 1, &src, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(sh, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GL shader compile failed: ") + log);
  }
  return sh;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  const GLuint a = compile(GL_VERTEX_SHADER, vs), b = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, a);
  glAttachShader(p, b);
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(b);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GL program link failed: ") + log);
  }
  return p;
}

void set_rgb(GLuint prog, const char* name, const Rgb& c) {
  glUniform3f(glGetUniformLocation(prog, name), c[0] / 255.f, c[1] / 255.f, c[2] / 255.f);
}

}  // namespace

struct Renderer::Gl {
  GLuint background = 0, beads = 0, flat = 0;
  GLuint vao_empty = 0, vao_beads = 0, vbo_beads = 0, vao_flat = 0, vbo_flat = 0;
  GLuint fbo_ms = 0, rb_ms_colour = 0, rb_ms_depth = 0;
  GLuint fbo = 0, rb_colour = 0, rb_depth = 0;
  int width = 0, height = 0, samples = -1;

  void ensure_targets(int w, int h, int s) {
    if (w == width && h == height && s == samples) return;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w > max_size || h > max_size)
      throw std::runtime_error("render: image " + std::to_string(w) + " x " + std::to_string(h) +
                               " px exceeds the GL limit of " + std::to_string(max_size) +
                               " px; lower --px-per-mm");
    release_targets();
    auto make = [&](GLuint& fb, GLuint& col, GLuint& dep, int ns) {
      glGenFramebuffers(1, &fb);
      glBindFramebuffer(GL_FRAMEBUFFER, fb);
      glGenRenderbuffers(1, &col);
      glBindRenderbuffer(GL_RENDERBUFFER, col);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, ns, GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, col);
      glGenRenderbuffers(1, &dep);
      glBindRenderbuffer(GL_RENDERBUFFER, dep);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, ns, GL_DEPTH_COMPONENT24, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, dep);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("render: framebuffer incomplete (" + std::to_string(w) + " x " +
                                 std::to_string(h) + ", " + std::to_string(ns) + " samples)");
    };
    make(fbo, rb_colour, rb_depth, 0);
    if (s > 0) make(fbo_ms, rb_ms_colour, rb_ms_depth, s);
    width = w; height = h; samples = s;
  }
  void release_targets() {
    for (GLuint* fb : {&fbo, &fbo_ms}) if (*fb) glDeleteFramebuffers(1, fb), *fb = 0;
    for (GLuint* rb : {&rb_colour, &rb_depth, &rb_ms_colour, &rb_ms_depth})
      if (*rb) glDeleteRenderbuffers(1, rb), *rb = 0;
    width = height = 0; samples = -1;
  }
};

Renderer::Renderer(std::unique_ptr<GlContext> context) : context_(std::move(context)), gl_(std::make_unique<Gl>()) {
  context_->make_current();
  Gl& g = *gl_;
  g.background = link(kBackgroundVs, kBackgroundFs);
  g.beads = link(kBeadVs, kBeadFs);
  g.flat = link(kFlatVs, kFlatFs);
  glGenVertexArrays(1, &g.vao_empty);
  glGenVertexArrays(1, &g.vao_beads);
  glGenBuffers(1, &g.vbo_beads);
  glBindVertexArray(g.vao_beads);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo_beads);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<void*>(4 * sizeof(float)));
  glVertexAttribDivisor(1, 1);
  glGenVertexArrays(1, &g.vao_flat);
  glGenBuffers(1, &g.vbo_flat);
  glBindVertexArray(g.vao_flat);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo_flat);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  context_->make_current();
  Gl& g = *gl_;
  g.release_targets();
  glDeleteBuffers(1, &g.vbo_beads);
  glDeleteBuffers(1, &g.vbo_flat);
  GLuint vaos[] = {g.vao_empty, g.vao_beads, g.vao_flat};
  glDeleteVertexArrays(3, vaos);
  glDeleteProgram(g.background);
  glDeleteProgram(g.beads);
  glDeleteProgram(g.flat);
}

Image Renderer::draw(const Snapshot& s, const std::vector<std::size_t>& beads, const View& v) {
  if (v.width <= 0 || v.height <= 0) throw std::runtime_error("render: empty image size");
  context_->make_current();
  Gl& g = *gl_;
  // Multisampled buffers cost 8 bytes per sample; above kMaxSamples (about 400 MB of GL
  // buffers, e.g. 20 px/mm over a 300 mm drum) use fewer samples: the beads are large there.
  constexpr double kMaxSamples = 50e6;
  int samples = std::max(0, v.msaa_samples);
  while (samples > 0 && double(v.width) * v.height * samples > kMaxSamples) samples /= 2;
  if (samples == 1) samples = 0;
  g.ensure_targets(v.width, v.height, samples);
  glBindFramebuffer(GL_FRAMEBUFFER, samples > 0 ? g.fbo_ms : g.fbo);
  glViewport(0, 0, v.width, v.height);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);

  const float axis_gl[2] = {static_cast<float>(v.axis_px.x()), static_cast<float>(v.height - v.axis_px.y())};
  const float ppm = static_cast<float>(v.px_per_mm);
  const float radius_mm = static_cast<float>(0.5e3 * s.drum.inner_diameter_m);
  const float half_depth_mm = static_cast<float>(0.5e3 * s.drum.depth_m);

  // 1. Background.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glUseProgram(g.background);
  glUniform2fv(glGetUniformLocation(g.background, "u_axis_gl"), 1, axis_gl);
  glUniform1f(glGetUniformLocation(g.background, "u_ppm"), ppm);
  glUniform1f(glGetUniformLocation(g.background, "u_radius"), radius_mm);
  glUniform1f(glGetUniformLocation(g.background, "u_rim"), static_cast<float>(v.rim_width_mm));
  set_rgb(g.background, "u_inside", v.inside);
  set_rgb(g.background, "u_rim_colour", v.rim);
  set_rgb(g.background, "u_outside", v.outside);
  glBindVertexArray(g.vao_empty);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // 2. Beads.
  if (!beads.empty()) {
    std::vector<float> inst;
    inst.reserve(beads.size() * 8);
    const double depth_mm = 1e3 * s.drum.depth_m;
    for (std::size_t i : beads) {
      const auto& p = s.position[i];
      const double r_mm = 1e3 * s.radius[i];
      const int c = s.cls[i];
      Rgb col = (c >= 0 && static_cast<std::size_t>(c) < s.classes.size()) ? s.classes[c].colour : Rgb{255, 0, 255};
      double bright = 1.0;
      if (v.darkening_per_mm > 0) {
        const double behind = std::max(0.0, 0.5 * depth_mm - 1e3 * p.z() - r_mm);
        bright = std::exp(-v.darkening_per_mm * behind);
      }
      inst.insert(inst.end(), {static_cast<float>(1e3 * p.x()), static_cast<float>(1e3 * p.y()),
                               static_cast<float>(1e3 * p.z()), static_cast<float>(r_mm),
                               col[0] / 255.f, col[1] / 255.f, col[2] / 255.f, static_cast<float>(bright)});
    }
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_beads);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(inst.size() * sizeof(float)), inst.data(), GL_STREAM_DRAW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (samples > 0) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glUseProgram(g.beads);
    glUniform2fv(glGetUniformLocation(g.beads, "u_axis_gl"), 1, axis_gl);
    glUniform2f(glGetUniformLocation(g.beads, "u_size"), static_cast<float>(v.width), static_cast<float>(v.height));
    glUniform1f(glGetUniformLocation(g.beads, "u_ppm"), ppm);
    glUniform1f(glGetUniformLocation(g.beads, "u_half_depth"), half_depth_mm);
    glUniform1f(glGetUniformLocation(g.beads, "u_lens"), std::isfinite(v.lens_distance_mm) ? static_cast<float>(v.lens_distance_mm) : 0.f);
    const Eigen::Vector3d l = v.light_direction.normalized();
    if (!(l.z() > 0.05)) throw std::runtime_error("render: the light must shine from the camera's side (light_direction z > 0)");
    glUniform3f(glGetUniformLocation(g.beads, "u_light"), float(l.x()), float(l.y()), float(l.z()));
    glUniform1f(glGetUniformLocation(g.beads, "u_ambient"), static_cast<float>(v.ambient));
    glUniform1f(glGetUniformLocation(g.beads, "u_specular"), static_cast<float>(v.specular));
    glUniform1f(glGetUniformLocation(g.beads, "u_depth_near"), -10.f);
    glUniform1f(glGetUniformLocation(g.beads, "u_depth_span"), static_cast<float>(depth_mm + 20.0));
    glBindVertexArray(g.vao_beads);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(beads.size()));
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_DEPTH_TEST);
  }

  // 3. Baffles: radial plates from the wall inwards, first at angle_rad, equidistant.
  if (s.drum.baffles > 0 && s.drum.baffle_height_m > 0) {
    std::vector<float> quads;
    const double r_out = radius_mm + 0.5 * v.rim_width_mm, r_in = radius_mm - 1e3 * s.drum.baffle_height_m;
    const double half_t = 0.5e3 * std::max(s.drum.baffle_thickness_m, 1e-4);
    for (int k = 0; k < s.drum.baffles; ++k) {
      const double a = s.drum.angle_rad + 2.0 * M_PI * k / s.drum.baffles;
      const Eigen::Vector2d u(std::cos(a), std::sin(a)), n(-std::sin(a), std::cos(a));
      const Eigen::Vector2d c[4] = {r_in * u - half_t * n, r_out * u - half_t * n, r_out * u + half_t * n,
                                    r_in * u + half_t * n};
      for (int idx : {0, 1, 2, 0, 2, 3}) quads.insert(quads.end(), {float(c[idx].x()), float(c[idx].y())});
    }
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_flat);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quads.size() * sizeof(float)), quads.data(), GL_STREAM_DRAW);
    glUseProgram(g.flat);
    glUniform2fv(glGetUniformLocation(g.flat, "u_axis_gl"), 1, axis_gl);
    glUniform2f(glGetUniformLocation(g.flat, "u_size"), static_cast<float>(v.width), static_cast<float>(v.height));
    glUniform1f(glGetUniformLocation(g.flat, "u_ppm"), ppm);
    set_rgb(g.flat, "u_colour", v.baffle);
    glBindVertexArray(g.vao_flat);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads.size() / 2));
  }
  glBindVertexArray(0);

  // 4. Resolve and read back (GL rows bottom-up -> image rows top-down).
  if (samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo_ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fbo);
    glBlitFramebuffer(0, 0, v.width, v.height, 0, 0, v.width, v.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
  Image img(v.width, v.height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, v.width, v.height, GL_RGB, GL_UNSIGNED_BYTE, img.rgb.data());
  const GLenum err = glGetError();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (err != GL_NO_ERROR) throw std::runtime_error("render: GL error " + std::to_string(err));
  const std::size_t row = static_cast<std::size_t>(v.width) * 3;
  for (int y = 0; y < v.height / 2; ++y)
    std::swap_ranges(img.rgb.begin() + y * row, img.rgb.begin() + (y + 1) * row, img.rgb.begin() + (v.height - 1 - y) * row);
  return img;
}

Renderer& default_renderer() {
  static Renderer* r = new Renderer(make_gl_context());   // intentionally never destroyed
  return *r;
}

}  // namespace tumble::render
