#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace stratosat {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw std::runtime_error("OffscreenContext: buffer size must be positive, got " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer, no shared context
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: could not create an OpenGL context");
  ctx_ = ctx;
  buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(ctx);
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  OSMesaContext ctx = static_cast<OSMesaContext>(ctx_);
  if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(ctx);
}

void OffscreenContext::MakeCurrent() {
  OSMesaContext ctx = static_cast<OSMesaContext>(ctx_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: could not make the OpenGL context current");
  }
}

}  // namespace stratosat
