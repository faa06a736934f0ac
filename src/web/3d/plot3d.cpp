// plot3d.cpp — see plot3d.hpp: the WebGL2 3D renderer of the rotation figures and its embind class Plot3D.
//
// Section index
//   1. Helpers (JS arrays, matrices)
//   2. Context, programs, lifetime
//   3. Camera
//   4. Scene (add* functions)
//   5. Render and coordinate queries
//   6. Bindings
#include "plot3d.hpp"

#include <algorithm>
#include <cmath>

#include <emscripten/bind.h>
#include <glm/gtc/type_ptr.hpp>

#include "shaders.hpp"

namespace tl::web {

using emscripten::val;

// ---- 1. Helpers ---------------------------------------------------------------------------------------
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

bool finite_small(double v) { return std::isfinite(v) && std::fabs(v) <= kPlot3dMaxAbs; }

// JS array (or typed array) of numbers -> doubles, every one finite and within kPlot3dMaxAbs; false otherwise.
// A Float64Array is copied in one step (element by element, a long list costs one embind call per number).
bool js_numbers(const val& v, std::vector<double>& out, unsigned max_len) {
    if (v.isNull() || v.isUndefined()) return false;
    const val len = v["length"];
    if (!len.isNumber()) return false;
    const double n = len.as<double>();
    if (!(n >= 0) || n > max_len) return false;
    if (v.instanceof(val::global("Float64Array"))) {   // one bulk copy (a figure's long line lists)
        out = emscripten::convertJSArrayToNumberVector<double>(v);
        for (double x : out) if (!finite_small(x)) return false;
        return true;
    }
    out.resize(static_cast<size_t>(n));
    for (unsigned i = 0; i < out.size(); ++i) {
        const val e = v[i];
        if (!e.isNumber()) return false;
        out[i] = e.as<double>();
        if (!finite_small(out[i])) return false;
    }
    return true;
}

// 16 numbers, rows first (as the core prints a 4x4) -> column-major floats for GL.
bool js_model(const val& v, std::array<float, 16>& out, Mat4* m = nullptr) {
    std::vector<double> r;
    if (!js_numbers(v, r, 16) || r.size() != 16) return false;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) out[col * 4 + row] = static_cast<float>(r[row * 4 + col]);
    if (m) for (int row = 0; row < 4; ++row) for (int col = 0; col < 4; ++col) (*m)[col][row] = r[row * 4 + col];
    return true;
}

bool rgba(double r, double g, double b, double a, std::array<float, 4>& out) {
    for (double c : {r, g, b, a}) if (!std::isfinite(c)) return false;
    auto cl = [](double c) { return static_cast<float>(std::clamp(c, 0.0, 1.0)); };
    out = {cl(r), cl(g), cl(b), cl(a)};
    return true;
}

bool width_ok(double w) { return std::isfinite(w) && w >= 0; }
float half_of(double w) { return static_cast<float>(std::min(w, kPlot3dMaxWidthPx) / 2); }

val vec3_js(const Vec3d& v) {
    val a = val::array();
    a.call<void>("push", v.x, v.y, v.z);
    return a;
}

glm::mat4 to_float(const Mat4& m) { return glm::mat4(m); }

}  // namespace

// ---- 2. Context, programs, lifetime --------------------------------------------------------------
Plot3D::Plot3D(std::string selector) {
    ctx_ = create_context(selector, true);
    if (!ctx_.ok()) { error_ = "WebGL2 is not available on " + selector; return; }
    init_gl();
    watch_.start(selector, [this] {
        if (!ctx_.ok()) return;
        mesh_prog_ = line_prog_ = mesh_vao_ = mesh_vbo_ = line_vao_ = line_vbo_ = 0;   // died with the old context
        error_.clear();
        init_gl();
        render();
    });
}

void Plot3D::init_gl() {
    ctx_.make_current();
    mesh_prog_ = make_program(shaders::plot3d_mesh_vs, shaders::plot3d_mesh_fs, error_);
    if (!mesh_prog_) return;
    line_prog_ = make_program(shaders::plot3d_line_vs, shaders::plot3d_line_fs, error_);
    if (!line_prog_) return;
    um_model_ = glGetUniformLocation(mesh_prog_, "u_model");
    um_view_ = glGetUniformLocation(mesh_prog_, "u_view");
    um_proj_ = glGetUniformLocation(mesh_prog_, "u_proj");
    um_normal_ = glGetUniformLocation(mesh_prog_, "u_normal");
    um_color_ = glGetUniformLocation(mesh_prog_, "u_color");
    um_lit_ = glGetUniformLocation(mesh_prog_, "u_lit");
    um_ortho_ = glGetUniformLocation(mesh_prog_, "u_ortho");
    ul_vp_ = glGetUniformLocation(line_prog_, "u_view_proj");
    ul_size_ = glGetUniformLocation(line_prog_, "u_size");
    ul_bias_ = glGetUniformLocation(line_prog_, "u_depth_bias");

    std::vector<float> mesh;
    build_builtin_meshes(mesh, ranges_);
    glGenVertexArrays(1, &mesh_vao_);
    glGenBuffers(1, &mesh_vbo_);
    glBindVertexArray(mesh_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(float)), mesh.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));

    glGenVertexArrays(1, &line_vao_);
    glGenBuffers(1, &line_vbo_);
    glBindVertexArray(line_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    const GLsizei stride = 15 * sizeof(float);   // a(3) b(3) corner(2) color(4) param(2) + 1 pad
    const int sizes[5] = {3, 3, 2, 4, 2};
    int offset = 0;
    for (int i = 0; i < 5; ++i) {
        glEnableVertexAttribArray(i);
        glVertexAttribPointer(i, sizes[i], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset * sizeof(float)));
        offset += sizes[i];
    }
    glBindVertexArray(0);
    glGetIntegerv(GL_SAMPLES, &samples_);
}

Plot3D::~Plot3D() { destroy(); }

void Plot3D::destroy() {
    watch_.stop();
    if (!ctx_.ok()) return;
    ctx_.make_current();
    for (GLuint* b : {&mesh_vbo_, &line_vbo_}) if (*b) glDeleteBuffers(1, b);
    for (GLuint* a : {&mesh_vao_, &line_vao_}) if (*a) glDeleteVertexArrays(1, a);
    if (mesh_prog_) glDeleteProgram(mesh_prog_);
    if (line_prog_) glDeleteProgram(line_prog_);
    mesh_prog_ = line_prog_ = mesh_vao_ = mesh_vbo_ = line_vao_ = line_vbo_ = 0;
    destroy_context(ctx_);
}

// ---- 3. Camera ----------------------------------------------------------------------------------------
void Plot3D::setView(double yaw, double pitch, double distance, double fovy, bool ortho) {
    if (!(std::isfinite(yaw) && std::isfinite(pitch) && std::isfinite(distance) && std::isfinite(fovy))) return;
    cam_.set_angles(yaw * kDeg, pitch * kDeg);
    cam_.set_distance(distance);
    cam_.set_fovy(fovy * kDeg);
    ortho_ = ortho;
    fixed_ = false;
}

void Plot3D::setTarget(double x, double y, double z) {
    if (finite_small(x) && finite_small(y) && finite_small(z)) cam_.set_target(Vec3d(x, y, z));
    fixed_ = false;
}

bool Plot3D::setMatrices(val view, val proj) {
    std::array<float, 16> unused;
    Mat4 v(1.0), p(1.0);
    if (!js_model(view, unused, &v) || !js_model(proj, unused, &p)) return false;
    fixed_view_ = v;
    fixed_proj_ = p;
    // an affine P (last row 0 0 0 1) is orthographic: the mesh shader lights along -z then
    fixed_ortho_ = p[0][3] == 0 && p[1][3] == 0 && p[2][3] == 0 && p[3][3] == 1;
    fixed_ = true;
    return true;
}

val Plot3D::view() const {
    val o = val::object();
    o.set("yaw", cam_.yaw() / kDeg);
    o.set("pitch", cam_.pitch() / kDeg);
    o.set("distance", cam_.distance());
    o.set("fovy", cam_.fovy() / kDeg);
    o.set("ortho", ortho_);
    o.set("target", vec3_js(cam_.target()));
    return o;
}

val Plot3D::cameraAxes() const {
    const Mat4 v = cam_.view();   // rows of its 3x3: right, up, back
    val o = val::object();
    o.set("eye", vec3_js(cam_.eye()));
    o.set("right", vec3_js(Vec3d(v[0][0], v[1][0], v[2][0])));
    o.set("up", vec3_js(Vec3d(v[0][1], v[1][1], v[2][1])));
    o.set("back", vec3_js(Vec3d(v[0][2], v[1][2], v[2][2])));
    return o;
}

// The orthographic view shows at the target's distance what the perspective one shows there.
void Plot3D::update_matrices() {
    if (fixed_) { view_m_ = fixed_view_; proj_m_ = fixed_proj_; return; }
    const double aspect = static_cast<double>(width_) / std::max(1, height_);
    view_m_ = cam_.view();
    if (!ortho_) { proj_m_ = cam_.projection(aspect); return; }
    const double fovy = aspect >= 1.0 ? cam_.fovy() : 2.0 * std::atan(std::tan(cam_.fovy() / 2) / aspect);
    const double top = cam_.distance() * std::tan(fovy / 2), right = top * aspect;
    const double n = std::max(cam_.distance() * 0.01, 1e-4), f = cam_.distance() * 10.0 + 10.0;
    proj_m_ = Mat4(1.0);
    proj_m_[0][0] = 1 / right;
    proj_m_[1][1] = 1 / top;
    proj_m_[2][2] = -2 / (f - n);
    proj_m_[3][2] = -(f + n) / (f - n);
}

void Plot3D::setBackground(double r, double g, double b) {
    std::array<float, 4> c;
    if (rgba(r, g, b, 1, c)) background_ = {c[0], c[1], c[2]};
}

// ---- 4. Scene -----------------------------------------------------------------------------------------
void Plot3D::clear() {
    meshes_.clear();
    segs_.clear();
    items_ = line_points_ = 0;
}

bool Plot3D::room(int items, int points) const {
    return items_ + items <= kPlot3dMaxItems && line_points_ + points <= kPlot3dMaxLinePoints;
}

bool Plot3D::addMesh(const std::string& kind, val model, double r, double g, double b, double a, bool lit) {
    MeshItem it;
    const auto k = std::find_if(ranges_.begin(), ranges_.end(), [&](const MeshRange& m) { return m.kind == kind; });
    if (k == ranges_.end() || !js_model(model, it.model) || !rgba(r, g, b, a, it.color) || !room(1, 0)) return false;
    it.range = static_cast<int>(k - ranges_.begin());
    it.lit = lit;
    meshes_.push_back(it);
    ++items_;
    return true;
}

void Plot3D::push_polyline(const std::vector<double>& p, bool pairs, const Rgba& c, double width) {
    const size_t n = p.size() / 3;
    const float half = half_of(width);
    auto pt = [&](size_t i) { return std::array<float, 3>{float(p[3 * i]), float(p[3 * i + 1]), float(p[3 * i + 2])}; };
    for (size_t i = 0; i + 1 < n; i += pairs ? 2 : 1) segs_.push_back({pt(i), pt(i + 1), c, half, false});
    ++items_;
    line_points_ += static_cast<int>(n);
}

bool Plot3D::addLines(val xyz, double r, double g, double b, double a, double width) {
    std::vector<double> p;
    Rgba c;
    if (!js_numbers(xyz, p, 3 * kPlot3dMaxLinePoints) || p.size() % 3 || !rgba(r, g, b, a, c) || !width_ok(width)) return false;
    if (!room(1, static_cast<int>(p.size() / 3))) return false;
    push_polyline(p, false, c, width);
    return true;
}

bool Plot3D::addSegments(val xyz, double r, double g, double b, double a, double width) {
    std::vector<double> p;
    Rgba c;
    if (!js_numbers(xyz, p, 3 * kPlot3dMaxLinePoints) || p.size() % 6 || !rgba(r, g, b, a, c) || !width_ok(width)) return false;
    if (!room(1, static_cast<int>(p.size() / 3))) return false;
    push_polyline(p, true, c, width);
    return true;
}

bool Plot3D::addArrow(double x0, double y0, double z0, double x1, double y1, double z1, double width, double r,
                      double g, double b, double a) {
    Rgba c;
    for (double v : {x0, y0, z0, x1, y1, z1}) if (!finite_small(v)) return false;
    if (!rgba(r, g, b, a, c) || !width_ok(width) || !room(2, 2)) return false;
    const Vec3d p0(x0, y0, z0), p1(x1, y1, z1), d = p1 - p0;
    const double len = glm::length(d);
    if (!(len > 1e-12)) return false;
    const double head = std::min(0.2 * len, 0.12), radius = head * 0.38;
    const Vec3d k = d / len, base = p1 - k * head;
    push_polyline({x0, y0, z0, base.x, base.y, base.z}, false, c, width);
    // the cone's frame: z along k, x and y any perpendicular pair
    const Vec3d helper = std::fabs(k.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
    const Vec3d u = glm::normalize(glm::cross(helper, k)), v = glm::cross(k, u);
    MeshItem it;
    const Vec3d cols[4] = {u * radius, v * radius, k * head, base};
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 3; ++row) it.model[col * 4 + row] = static_cast<float>(cols[col][row]);
        it.model[col * 4 + 3] = col == 3 ? 1.0f : 0.0f;
    }
    it.range = static_cast<int>(std::find_if(ranges_.begin(), ranges_.end(), [](const MeshRange& m) { return m.kind == "cone"; }) - ranges_.begin());
    it.color = c;
    it.lit = false;
    meshes_.push_back(it);
    ++items_;
    return true;
}

bool Plot3D::addPoint(double x, double y, double z, double size, double r, double g, double b, double a) {
    Rgba c;
    if (!finite_small(x) || !finite_small(y) || !finite_small(z) || !rgba(r, g, b, a, c) || !width_ok(size) || !room(1, 1)) return false;
    const std::array<float, 3> p{float(x), float(y), float(z)};
    segs_.push_back({p, p, c, half_of(size), true});
    ++items_;
    ++line_points_;
    return true;
}

bool Plot3D::addRing(val model, double radius, double width, double r, double g, double b, double a) {
    constexpr int kSegments = 96;
    std::array<float, 16> unused;
    Mat4 m(1.0);
    Rgba c;
    if (!js_model(model, unused, &m) || !finite_small(radius) || !(radius > 0) || !rgba(r, g, b, a, c) || !width_ok(width)) return false;
    if (!room(1, kSegments + 1)) return false;
    std::vector<double> p;
    for (int i = 0; i <= kSegments; ++i) {
        const double t = 2 * 3.14159265358979323846 * i / kSegments;
        const Vec4d q = m * Vec4d(radius * std::cos(t), radius * std::sin(t), 0, 1);
        if (!(std::fabs(q.w) > 1e-12)) return false;
        p.insert(p.end(), {q.x / q.w, q.y / q.w, q.z / q.w});
    }
    for (double v : p) if (!finite_small(v)) return false;
    push_polyline(p, false, c, width);
    return true;
}

// ---- 5. Render and coordinate queries ---------------------------------------------------------------
bool Plot3D::render() {
    if (!ok() || watch_.lost()) return false;
    ctx_.make_current();
    fit_drawing_buffer(ctx_, width_, height_);
    dpr_ = emscripten_get_device_pixel_ratio();
    if (!(dpr_ > 0)) dpr_ = 1;
    update_matrices();
    glViewport(0, 0, width_, height_);
    glClearColor(background_[0], background_[1], background_[2], 1);
    glClearDepthf(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    const glm::mat4 view = to_float(view_m_), proj = to_float(proj_m_);
    auto draw_meshes = [&](bool opaque) {
        glUseProgram(mesh_prog_);
        glBindVertexArray(mesh_vao_);
        glUniformMatrix4fv(um_view_, 1, GL_FALSE, glm::value_ptr(view));
        glUniformMatrix4fv(um_proj_, 1, GL_FALSE, glm::value_ptr(proj));
        glUniform1f(um_ortho_, (fixed_ ? fixed_ortho_ : ortho_) ? 1.0f : 0.0f);
        glDepthMask(opaque ? GL_TRUE : GL_FALSE);
        for (const MeshItem& it : meshes_) {
            if ((it.color[3] >= 1.0f) != opaque) continue;
            const glm::mat4 model = glm::make_mat4(it.model.data());
            glm::mat3 normal = glm::mat3(view * model);
            const float d = glm::determinant(normal);
            normal = std::fabs(d) > 1e-20f ? glm::transpose(glm::inverse(normal)) : normal;
            glUniformMatrix4fv(um_model_, 1, GL_FALSE, it.model.data());
            glUniformMatrix3fv(um_normal_, 1, GL_FALSE, glm::value_ptr(normal));
            glUniform4fv(um_color_, 1, it.color.data());
            glUniform1f(um_lit_, it.lit ? 1.0f : 0.0f);
            const MeshRange& r = ranges_[it.range];
            glDrawArrays(GL_TRIANGLES, r.first, r.count);
        }
        glDepthMask(GL_TRUE);
    };
    draw_meshes(true);

    // lines and points: 6 vertices (two triangles) per segment
    line_verts_.clear();
    line_verts_.reserve(segs_.size() * 6 * 15);
    const float px = static_cast<float>(dpr_);
    static const float corners[6][2] = {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}};
    for (const Seg& s : segs_) {
        for (const auto& cr : corners) {
            line_verts_.insert(line_verts_.end(), {s.a[0], s.a[1], s.a[2], s.b[0], s.b[1], s.b[2], cr[0], cr[1],
                                                   s.color[0], s.color[1], s.color[2], s.color[3], s.half * px,
                                                   s.point ? 1.0f : 0.0f, 0.0f});
        }
    }
    if (!line_verts_.empty()) {
        glUseProgram(line_prog_);
        glBindVertexArray(line_vao_);
        glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_verts_.size() * sizeof(float)), line_verts_.data(), GL_STREAM_DRAW);
        const glm::mat4 vp = proj * view;
        glUniformMatrix4fv(ul_vp_, 1, GL_FALSE, glm::value_ptr(vp));
        glUniform2f(ul_size_, static_cast<float>(width_), static_cast<float>(height_));
        glUniform1f(ul_bias_, 2e-4f);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(line_verts_.size() / 15));
    }
    draw_meshes(false);
    glBindVertexArray(0);
    return true;
}

val Plot3D::project(double x, double y, double z) const {
    val out = val::array();
    const Vec4d c = proj_m_ * (view_m_ * Vec4d(x, y, z, 1));
    if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) || !(c.w > 1e-12)) {
        out.call<void>("push", 0.0, 0.0, -1.0);
        return out;
    }
    const double cw = width_ / dpr_, ch = height_ / dpr_;
    const double px = (c.x / c.w * 0.5 + 0.5) * cw, py = (0.5 - c.y / c.w * 0.5) * ch, depth = c.z / c.w * 0.5 + 0.5;
    out.call<void>("push", std::isfinite(px) ? px : 0.0, std::isfinite(py) ? py : 0.0, std::isfinite(depth) ? depth : -1.0);
    return out;
}

val Plot3D::unproject(double px, double py) const {
    const double cw = width_ / dpr_, ch = height_ / dpr_;
    const double nx = std::isfinite(px) ? px / std::max(cw, 1e-9) * 2 - 1 : 0;
    const double ny = std::isfinite(py) ? 1 - py / std::max(ch, 1e-9) * 2 : 0;
    const Mat4 inv = glm::inverse(proj_m_ * view_m_);
    Vec4d a = inv * Vec4d(nx, ny, -1, 1), b = inv * Vec4d(nx, ny, 1, 1);
    Vec3d o(a / a.w), e(b / b.w);
    Vec3d d = e - o;
    const double len = glm::length(d);
    d = len > 0 && std::isfinite(len) ? d / len : -Vec3d(view_m_[0][2], view_m_[1][2], view_m_[2][2]);
    if (!(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z))) o = Vec3d(glm::inverse(view_m_)[3]);
    val r = val::object();
    r.set("origin", vec3_js(o));
    r.set("direction", vec3_js(d));
    return r;
}

// ---- 6. Bindings --------------------------------------------------------------------------------------
EMSCRIPTEN_BINDINGS(tl_plot3d) {
    emscripten::class_<Plot3D>("Plot3D")
        .constructor<std::string>()
        .function("ok", &Plot3D::ok)
        .function("contextLost", &Plot3D::contextLost)
        .function("error", &Plot3D::error)
        .function("msaaSamples", &Plot3D::msaaSamples)
        .function("destroy", &Plot3D::destroy)
        .function("setView", &Plot3D::setView)
        .function("setTarget", &Plot3D::setTarget)
        .function("setMatrices", &Plot3D::setMatrices)
        .function("useOrbit", &Plot3D::useOrbit)
        .function("view", &Plot3D::view)
        .function("cameraAxes", &Plot3D::cameraAxes)
        .function("setBackground", &Plot3D::setBackground)
        .function("clear", &Plot3D::clear)
        .function("addMesh", &Plot3D::addMesh)
        .function("addLines", &Plot3D::addLines)
        .function("addSegments", &Plot3D::addSegments)
        .function("addArrow", &Plot3D::addArrow)
        .function("addPoint", &Plot3D::addPoint)
        .function("addRing", &Plot3D::addRing)
        .function("render", &Plot3D::render)
        .function("project", &Plot3D::project)
        .function("unproject", &Plot3D::unproject);
}

}  // namespace tl::web
