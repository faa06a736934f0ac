// gl_util.hpp — WebGL2 plumbing shared by every renderer in src/web: one context per canvas,
// shader programs from the embedded .glsl sources, and error strings instead of aborts.
#pragma once
#include <functional>
#include <string>

#include <GLES3/gl3.h>
#include <emscripten/html5.h>

namespace tl::web {

// A WebGL2 context on the canvas found by CSS selector (e.g. "#compose-ts"). preserveDrawingBuffer
// is on so that tests and PNG export can read the pixels back after the frame.
struct GlContext {
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle = 0;
    std::string selector;
    bool ok() const { return handle > 0; }
    void make_current() const { emscripten_webgl_make_context_current(handle); }
};
GlContext create_context(const std::string& selector, bool antialias = true);
void destroy_context(GlContext& ctx);

// Size the drawing buffer to the canvas' CSS size times devicePixelRatio; returns true when it changed.
bool fit_drawing_buffer(const GlContext& ctx, int& width, int& height);

// Compile and link; on failure returns 0 and puts the driver's log into `error`.
// Survives a WebGL context loss (the GPU was reset, or WEBGL_lose_context): on `webglcontextlost` the
// default is prevented (so the browser may give the context back) and lost() is true; on
// `webglcontextrestored` every GL object of the old context is gone, and `on_restored` must make them
// again and redraw from the state kept on the CPU side. The page shows the notice (app.js). The owner
// must not move while watching (the callbacks keep its address); stop() or the destructor unhooks it.
class ContextWatch {
public:
    ContextWatch() = default;
    ~ContextWatch() { stop(); }
    ContextWatch(const ContextWatch&) = delete;
    ContextWatch& operator=(const ContextWatch&) = delete;
    void start(const std::string& selector, std::function<void()> on_restored);
    void stop();
    bool lost() const { return lost_; }
    int restores() const { return restores_; }

private:
    static EM_BOOL lost_cb(int, const void*, void* self);
    static EM_BOOL restored_cb(int, const void*, void* self);
    std::string selector_;
    std::function<void()> on_restored_;
    bool lost_ = false, active_ = false;
    int restores_ = 0;
};

GLuint make_program(const char* vertex_src, const char* fragment_src, std::string& error);

}  // namespace tl::web
