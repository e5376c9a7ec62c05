#pragma once
// The GL drawing of one view: background (inside, rim, outside), beads as instanced sphere
// impostors (a camera-facing quad per bead, the sphere's surface and depth computed per
// fragment: no point-sprite size cap, fast at 1e5 beads), then the baffles. Owns the context,
// shaders and framebuffers; reuse one Renderer for many images. One thread only.
#include "render/GlContext.hpp"
#include "render/Image.hpp"
#include "render/View.hpp"
#include "scenes/Snapshot.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace tumble::render {

class Renderer {
 public:
  explicit Renderer(std::unique_ptr<GlContext> context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the beads listed in `beads` (indices into s) with their class colours, and the drum
  // of s (rim, baffles at s.drum.angle_rad). Throws std::runtime_error on a GL failure.
  Image draw(const Snapshot& s, const std::vector<std::size_t>& beads, const View& view);

  const GlContext& context() const { return *context_; }

 private:
  struct Gl;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Gl> gl_;
};

// A process-wide renderer created on first use (an OSMesa context); for callers that render
// from one thread and do not want to manage a context. Never destroyed (exit-order safety).
Renderer& default_renderer();

}  // namespace tumble::render
