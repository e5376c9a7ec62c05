// GlContext on OSMesa (Mesa 22, llvmpipe): a GL 4.5 core context with a tiny 16 x 16 default
// buffer; all drawing goes to the renderer's framebuffer objects.
#include "render/GlContext.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace tumble::render {
namespace {

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(const GlContextSettings& settings) : buffer_(16 * 16 * 4) {
    int threads = settings.rasterizer_threads;
    if (threads <= 0) threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
    ::setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);   // 0: keep the user's value
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create a GL 4.5 core context (is Mesa's llvmpipe available?)");
    make_current();
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    description_ = std::string("OSMesa: ") + (version ? version : "?") + ", " + (renderer ? renderer : "?");
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
  std::string description() const override { return description_; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> make_gl_context(const GlContextSettings& settings) {
  return std::make_unique<OsmesaContext>(settings);
}

}  // namespace tumble::render
