#pragma once
// An off-screen OpenGL 4.5 core context, current on the calling thread. The renderer draws into
// its own framebuffer objects, so a context needs no window and no default framebuffer of any
// particular size: OSMesa today (OsmesaContext.cpp); an EGL surfaceless context can replace it
// by implementing this interface and make_gl_context().
//
// Threads: create, use and destroy a context from one thread. llvmpipe rasterises with its own
// worker threads (LP_NUM_THREADS); GlContextSettings sets that count before the first context.
#include <memory>
#include <string>

namespace tumble::render {

struct GlContextSettings {
  // llvmpipe rasteriser threads; 0 = this machine's cores, at most 8. An LP_NUM_THREADS already
  // in the environment wins (the user's choice).
  int rasterizer_threads = 0;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // e.g. "OSMesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
  virtual std::string description() const = 0;
};

// Creates the off-screen context (OSMesa, GL 4.5 core) and makes it current. Works with DISPLAY
// unset. Throws std::runtime_error when no such context can be created.
std::unique_ptr<GlContext> make_gl_context(const GlContextSettings& settings = {});

}  // namespace tumble::render
