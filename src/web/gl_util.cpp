// gl_util.cpp — see gl_util.hpp.
#include "gl_util.hpp"

#include <cmath>

namespace tl::web {

GlContext create_context(const std::string& selector, bool antialias) {
    EmscriptenWebGLContextAttributes attrs;
    emscripten_webgl_init_context_attributes(&attrs);
    attrs.majorVersion = 2;
    attrs.minorVersion = 0;
    attrs.alpha = false;
    attrs.depth = true;
    attrs.antialias = antialias;
    attrs.premultipliedAlpha = false;
    attrs.preserveDrawingBuffer = true;
    GlContext ctx;
    ctx.selector = selector;
    ctx.handle = emscripten_webgl_create_context(selector.c_str(), &attrs);
    return ctx;
}

void destroy_context(GlContext& ctx) {
    if (ctx.ok()) emscripten_webgl_destroy_context(ctx.handle);
    ctx.handle = 0;
}

bool fit_drawing_buffer(const GlContext& ctx, int& width, int& height) {
    double css_w = 0, css_h = 0;
    emscripten_get_element_css_size(ctx.selector.c_str(), &css_w, &css_h);
    const double dpr = emscripten_get_device_pixel_ratio();
    const int w = std::max(1, static_cast<int>(std::lround(css_w * dpr)));
    const int h = std::max(1, static_cast<int>(std::lround(css_h * dpr)));
    int cur_w = 0, cur_h = 0;
    emscripten_get_canvas_element_size(ctx.selector.c_str(), &cur_w, &cur_h);
    width = w;
    height = h;
    if (cur_w == w && cur_h == h) return false;
    emscripten_set_canvas_element_size(ctx.selector.c_str(), w, h);
    return true;
}

void ContextWatch::start(const std::string& selector, std::function<void()> on_restored) {
    stop();
    selector_ = selector;
    on_restored_ = std::move(on_restored);
    emscripten_set_webglcontextlost_callback(selector_.c_str(), this, EM_FALSE, &ContextWatch::lost_cb);
    emscripten_set_webglcontextrestored_callback(selector_.c_str(), this, EM_FALSE, &ContextWatch::restored_cb);
    active_ = true;
}

void ContextWatch::stop() {
    if (!active_) return;
    emscripten_set_webglcontextlost_callback(selector_.c_str(), nullptr, EM_FALSE, nullptr);
    emscripten_set_webglcontextrestored_callback(selector_.c_str(), nullptr, EM_FALSE, nullptr);
    active_ = false;
}

EM_BOOL ContextWatch::lost_cb(int, const void*, void* self) {
    static_cast<ContextWatch*>(self)->lost_ = true;
    return EM_TRUE;   // preventDefault: ask for the context back
}

EM_BOOL ContextWatch::restored_cb(int, const void*, void* self) {
    auto* w = static_cast<ContextWatch*>(self);
    w->lost_ = false;
    ++w->restores_;
    if (w->on_restored_) w->on_restored_();
    return EM_TRUE;
}

static GLuint compile(GLenum type, const char* src, std::string& error) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

GLuint make_program(const char* vertex_src, const char* fragment_src, std::string& error) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_src, error);
    if (!vs) return 0;
    GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src, error);
    if (!fs) { glDeleteShader(vs); return 0; }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        error = std::string("link: ") + log;
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

}  // namespace tl::web
