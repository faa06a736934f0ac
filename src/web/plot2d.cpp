// plot2d.cpp — see plot2d.hpp: the WebGL2 plot renderer of the 2D figures and its embind class Plot2D.
//
// Section index
//   1. Helpers (colours, JS matrices and point lists)
//   2. Context, program, lifetime
//   3. Scene (add* functions)
//   4. Geometry: homogeneous clipping, lines as quads, discs, fills
//   5. Render and coordinate queries
//   6. Bindings
#include "plot2d.hpp"

#include <algorithm>
#include <cmath>

#include <emscripten/bind.h>

#include "shaders.hpp"

namespace tl::web {

using emscripten::val;

// ---- 1. Helpers ---------------------------------------------------------------------------------------
static int hexval(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool parse_color(const std::string& s, std::array<float, 4>& out) {
    if (s.empty() || s[0] != '#') return false;
    const std::string h = s.substr(1);
    for (char c : h) if (hexval(c) < 0) return false;
    if (h.size() == 3) {
        for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(hexval(h[i]) * 17) / 255.0f;
        out[3] = 1.0f;
        return true;
    }
    if (h.size() != 6 && h.size() != 8) return false;
    for (size_t i = 0; i < h.size() / 2; ++i) out[i] = static_cast<float>(hexval(h[2 * i]) * 16 + hexval(h[2 * i + 1])) / 255.0f;
    if (h.size() == 6) out[3] = 1.0f;
    return true;
}

// JS array of 9 finite numbers (rows first) -> Mat3; false otherwise.
static bool js_mat3(const val& v, Mat3& out) {
    if (!v.isArray() || v["length"].as<unsigned>() != 9) return false;
    std::array<double, 9> r{};
    for (unsigned i = 0; i < 9; ++i) {
        const val e = v[i];
        if (!e.isNumber()) return false;
        r[i] = e.as<double>();
        if (!std::isfinite(r[i])) return false;
    }
    out = from_rows(r);
    return true;
}

// JS array [x0, y0, x1, y1, …] -> points; false when odd or not finite.
static bool js_points(const val& v, std::vector<Vec2>& out) {
    if (!v.isArray()) return false;
    const unsigned n = v["length"].as<unsigned>();
    if (n % 2) return false;
    out.clear();
    for (unsigned i = 0; i < n; i += 2) {
        const val a = v[i], b = v[i + 1];
        if (!a.isNumber() || !b.isNumber()) return false;
        const double x = a.as<double>(), y = b.as<double>();
        if (!std::isfinite(x) || !std::isfinite(y)) return false;
        out.emplace_back(x, y);
    }
    return true;
}

static std::array<float, 4> color_or(const std::string& s, std::array<float, 4> fallback) {
    std::array<float, 4> c;
    return parse_color(s, c) ? c : fallback;
}

// ---- 2. Context, program, lifetime ---------------------------------------------------------------
Plot2D::Plot2D(std::string selector) {
    ctx_ = create_context(selector, true);
    if (!ctx_.ok()) { error_ = "WebGL2 is not available on " + selector; return; }
    init_gl();
    // after a context loss the GL objects are made again and the scene (items_, kept here) redrawn
    watch_.start(selector, [this] {
        if (!ctx_.ok()) return;
        program_ = vao_ = vbo_ = 0;   // the old names died with the old context
        error_.clear();
        init_gl();
        render();
    });
}

void Plot2D::init_gl() {
    ctx_.make_current();
    program_ = make_program(shaders::plot_vs, shaders::plot_fs, error_);
    if (!program_) return;
    u_size_ = glGetUniformLocation(program_, "u_size");
    u_dash_ = glGetUniformLocation(program_, "u_dash");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const GLsizei stride = 10 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(8 * sizeof(float)));
    glBindVertexArray(0);
}

Plot2D::~Plot2D() { destroy(); }

void Plot2D::destroy() {
    watch_.stop();
    if (!ctx_.ok()) return;
    ctx_.make_current();
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (program_) glDeleteProgram(program_);
    vbo_ = vao_ = program_ = 0;
    destroy_context(ctx_);
}

// ---- 3. Scene -------------------------------------------------------------------------------------------
void Plot2D::setView(double xmin, double xmax, double ymin, double ymax) {
    if (!(std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax))) return;
    if (!(xmax - xmin > 1e-9) || !(ymax - ymin > 1e-9)) return;
    req_[0] = xmin; req_[1] = xmax; req_[2] = ymin; req_[3] = ymax;
}

void Plot2D::setBackground(const std::string& color) { background_ = color_or(color, background_); }

void Plot2D::clear() { items_.clear(); }

void Plot2D::addGrid(val m, double extent, double step, const std::string& color, double width) {
    Item it{Item::Grid};
    if (!js_mat3(m, it.m)) { error_ = "addGrid: the matrix must be 9 finite numbers"; return; }
    if (!(extent > 0) || !(step > 0) || extent / step > 400) { error_ = "addGrid: bad extent or step"; return; }
    it.extent = extent; it.step = step; it.width = width;
    it.stroke = color_or(color, {0.8f, 0.8f, 0.8f, 1});
    items_.push_back(it);
}

void Plot2D::addAxes(const std::string& color, double width) {
    Item it{Item::Axes};
    it.stroke = color_or(color, {0.2f, 0.2f, 0.2f, 1});
    it.width = width;
    items_.push_back(it);
}

void Plot2D::addPolygon(val m, val points, const std::string& fill, const std::string& stroke, double width, bool dashed) {
    Item it{Item::Polygon};
    if (!js_mat3(m, it.m) || !js_points(points, it.pts) || it.pts.size() < 2) {
        error_ = "addPolygon: expected a matrix and at least 2 points";
        return;
    }
    it.has_fill = parse_color(fill, it.fill);
    it.has_stroke = parse_color(stroke, it.stroke);
    it.width = width; it.dashed = dashed; it.closed = true;
    items_.push_back(it);
}

void Plot2D::addPolyline(val m, val points, const std::string& color, double width, bool dashed, bool closed) {
    Item it{Item::Polyline};
    if (!js_mat3(m, it.m) || !js_points(points, it.pts) || it.pts.size() < 2) {
        error_ = "addPolyline: expected a matrix and at least 2 points";
        return;
    }
    it.stroke = color_or(color, {0, 0, 0, 1});
    it.width = width; it.dashed = dashed; it.closed = closed;
    items_.push_back(it);
}

void Plot2D::addPoint(double x, double y, const std::string& color, double radius) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    Item it{Item::Point};
    it.pts = {Vec2(x, y)};
    it.fill = color_or(color, {0, 0, 0, 1});
    it.radius = radius;
    items_.push_back(it);
}

void Plot2D::addRing(double x, double y, const std::string& color, double radius, double width) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    Item it{Item::Ring};
    it.pts = {Vec2(x, y)};
    it.stroke = color_or(color, {0, 0, 0, 1});
    it.radius = radius; it.width = width;
    items_.push_back(it);
}

void Plot2D::addArrow(double x0, double y0, double x1, double y1, const std::string& color, double width) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
    Item it{Item::Arrow};
    it.pts = {Vec2(x0, y0), Vec2(x1, y1)};
    it.stroke = color_or(color, {0, 0, 0, 1});
    it.width = width;
    items_.push_back(it);
}

// ---- 4. Geometry ---------------------------------------------------------------------------------------
static constexpr double kMargin = 64;   // clip this many pixels outside the buffer (hides caps and joints)

Plot2D::H Plot2D::to_pixel_h(const Mat3& m, Vec2 p) const {
    const Vec3 h = m * Vec3(p.x, p.y, 1.0);
    return H{(h.x - xmin_ * h.z) * scale_, (ymax_ * h.z - h.y) * scale_, h.z};
}

void Plot2D::vertex(Vec2 p, const Rgba& c, float lx, float ly, float kind, float param) {
    const float v[10] = {static_cast<float>(p.x), static_cast<float>(p.y), c[0], c[1], c[2], c[3], lx, ly, kind, param};
    verts_.insert(verts_.end(), v, v + 10);
}

void Plot2D::triangle_px(Vec2 a, Vec2 b, Vec2 c, const Rgba& col) {
    vertex(a, col, 0, 0, 0, 0);
    vertex(b, col, 0, 0, 0, 0);
    vertex(c, col, 0, 0, 0, 0);
}

void Plot2D::line_px(Vec2 a, Vec2 b, double half, const Rgba& c, bool dashed, double along0) {
    const Vec2 d = b - a;
    const double len = std::sqrt(d.x * d.x + d.y * d.y);
    if (!(len > 1e-9)) return;
    const Vec2 u = d / len, n(-u.y, u.x);
    const double e = half + 1.0;                     // one pixel of feather on each side
    const float kind = dashed ? 3.0f : 1.0f, hw = static_cast<float>(half);
    const Vec2 a1 = a + n * e, a2 = a - n * e, b1 = b + n * e, b2 = b - n * e;
    const float s0 = static_cast<float>(along0), s1 = static_cast<float>(along0 + len), fe = static_cast<float>(e);
    vertex(a1, c, fe, s0, kind, hw); vertex(a2, c, -fe, s0, kind, hw); vertex(b1, c, fe, s1, kind, hw);
    vertex(a2, c, -fe, s0, kind, hw); vertex(b2, c, -fe, s1, kind, hw); vertex(b1, c, fe, s1, kind, hw);
}

void Plot2D::disc_px(Vec2 c, double r, const Rgba& col) {
    const double e = r + 1.0;
    const float fe = static_cast<float>(e), fr = static_cast<float>(r);
    const Vec2 p00 = c + Vec2(-e, -e), p10 = c + Vec2(e, -e), p01 = c + Vec2(-e, e), p11 = c + Vec2(e, e);
    vertex(p00, col, -fe, -fe, 2, fr); vertex(p10, col, fe, -fe, 2, fr); vertex(p11, col, fe, fe, 2, fr);
    vertex(p00, col, -fe, -fe, 2, fr); vertex(p11, col, fe, fe, 2, fr); vertex(p01, col, -fe, fe, 2, fr);
}

void Plot2D::ring_px(Vec2 c, double r, double half, const Rgba& col) {
    const int n = 48;
    for (int i = 0; i < n; ++i) {
        const double t0 = 2 * M_PI * i / n, t1 = 2 * M_PI * (i + 1) / n;
        const Vec2 a = c + r * Vec2(std::cos(t0), std::sin(t0)), b = c + r * Vec2(std::cos(t1), std::sin(t1));
        line_px(a, b, half, col, false);
        disc_px(b, half, col);
    }
}

void Plot2D::segment_h(H a, H b, double half, const Rgba& c, bool dashed, bool joints) {
    auto f = [&](int k, const H& h) {
        switch (k) {
            case 0: return h.x + kMargin * h.w;
            case 1: return (width_ + kMargin) * h.w - h.x;
            case 2: return h.y + kMargin * h.w;
            default: return (height_ + kMargin) * h.w - h.y;
        }
    };
    // Split at w = 0: each side is an ordinary segment once its sign is made positive (h ~ -h).
    H pieces[2][2];
    int np = 0;
    if (a.w >= 0 && b.w >= 0) { pieces[np][0] = a; pieces[np][1] = b; ++np; }
    else if (a.w <= 0 && b.w <= 0) { pieces[np][0] = H{-a.x, -a.y, -a.w}; pieces[np][1] = H{-b.x, -b.y, -b.w}; ++np; }
    else {
        const double t = a.w / (a.w - b.w);
        const H m{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), 0.0};
        H p0 = a, p1 = m, q0 = m, q1 = b;
        if (a.w < 0) { p0 = H{-a.x, -a.y, -a.w}; p1 = H{-m.x, -m.y, 0.0}; }
        if (b.w < 0) { q0 = H{-m.x, -m.y, 0.0}; q1 = H{-b.x, -b.y, -b.w}; }
        pieces[np][0] = p0; pieces[np][1] = p1; ++np;
        pieces[np][0] = q0; pieces[np][1] = q1; ++np;
    }
    for (int i = 0; i < np; ++i) {
        const H& A = pieces[i][0];
        const H& B = pieces[i][1];
        double t0 = 0, t1 = 1;
        bool visible = true;
        for (int k = 0; k < 4 && visible; ++k) {
            const double fa = f(k, A), fb = f(k, B);
            if (fa < 0 && fb < 0) { visible = false; break; }
            if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
            else if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
        }
        if (!visible || t0 > t1) continue;
        const H P{A.x + t0 * (B.x - A.x), A.y + t0 * (B.y - A.y), A.w + t0 * (B.w - A.w)};
        const H Q{A.x + t1 * (B.x - A.x), A.y + t1 * (B.y - A.y), A.w + t1 * (B.w - A.w)};
        if (!(P.w > 1e-300) || !(Q.w > 1e-300)) continue;
        const Vec2 p(P.x / P.w, P.y / P.w), q(Q.x / Q.w, Q.y / Q.w);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(q.x) || !std::isfinite(q.y)) continue;
        line_px(p, q, half, c, dashed);
        if (joints) {
            if (t0 == 0) disc_px(p, half, c);
            if (t1 == 1) disc_px(q, half, c);
        }
    }
}

void Plot2D::fill_polygon_h(const std::vector<H>& poly, const Rgba& c) {
    // Sutherland–Hodgman against W > 0 and the four sides, in homogeneous coordinates.
    double mag = 0;
    for (const H& h : poly) mag = std::max({mag, std::fabs(h.x), std::fabs(h.y), std::fabs(h.w)});
    const double eps = mag * 1e-12;
    auto f = [&](int k, const H& h) {
        switch (k) {
            case 0: return h.w - eps;
            case 1: return h.x + kMargin * h.w;
            case 2: return (width_ + kMargin) * h.w - h.x;
            case 3: return h.y + kMargin * h.w;
            default: return (height_ + kMargin) * h.w - h.y;
        }
    };
    std::vector<H> cur = poly, next;
    for (int k = 0; k < 5 && cur.size() >= 3; ++k) {
        next.clear();
        for (size_t i = 0; i < cur.size(); ++i) {
            const H& S = cur[i];
            const H& E = cur[(i + 1) % cur.size()];
            const double fs = f(k, S), fe = f(k, E);
            if ((fs >= 0) != (fe >= 0)) {
                const double t = fs / (fs - fe);
                next.push_back(H{S.x + t * (E.x - S.x), S.y + t * (E.y - S.y), S.w + t * (E.w - S.w)});
            }
            if (fe >= 0) next.push_back(E);
        }
        cur.swap(next);
    }
    if (cur.size() < 3) return;
    std::vector<Vec2> px;
    for (const H& h : cur) {
        if (!(h.w > 0)) return;
        px.emplace_back(h.x / h.w, h.y / h.w);
    }
    for (size_t i = 1; i + 1 < px.size(); ++i) triangle_px(px[0], px[i], px[i + 1], c);
}

void Plot2D::build(const Item& it) {
    const double half = std::max(0.25, it.width * dpr_ * 0.5);
    switch (it.type) {
        case Item::Grid: {
            const int n = static_cast<int>(std::floor(it.extent / it.step + 1e-9));
            for (int k = -n; k <= n; ++k) {
                const double v = k * it.step;
                segment_h(to_pixel_h(it.m, Vec2(v, -it.extent)), to_pixel_h(it.m, Vec2(v, it.extent)), half, it.stroke, false, false);
                segment_h(to_pixel_h(it.m, Vec2(-it.extent, v)), to_pixel_h(it.m, Vec2(it.extent, v)), half, it.stroke, false, false);
            }
            break;
        }
        case Item::Axes: {
            const double ox = (0 - xmin_) * scale_, oy = (ymax_ - 0) * scale_;
            const double head = 5 * dpr_ + 4 * half;
            // x axis and y axis across the whole window, with arrow heads at the positive ends
            line_px(Vec2(0, oy), Vec2(width_ - head, oy), half, it.stroke, false);
            line_px(Vec2(ox, height_), Vec2(ox, head), half, it.stroke, false);
            const double hw = head * 0.45;
            triangle_px(Vec2(width_, oy), Vec2(width_ - head, oy - hw), Vec2(width_ - head, oy + hw), it.stroke);
            triangle_px(Vec2(ox, 0), Vec2(ox - hw, head), Vec2(ox + hw, head), it.stroke);
            // unit ticks (every 1, 2, 5, 10, … units so that ticks stay at least 18 CSS px apart)
            double step = 1;
            for (int e = 0; step * scale_ < 18 * dpr_ && e < 30; ++e) step *= (e % 3 == 1) ? 2.5 : 2;   // 1, 2, 5, 10, 20, 50…
            const double tick = 4 * dpr_;
            for (double x = std::ceil(xmin_ / step) * step; x <= xmax_; x += step) {
                if (std::fabs(x) < 1e-9) continue;
                const double px = (x - xmin_) * scale_;
                line_px(Vec2(px, oy - tick), Vec2(px, oy + tick), half, it.stroke, false);
            }
            for (double y = std::ceil(ymin_ / step) * step; y <= ymax_; y += step) {
                if (std::fabs(y) < 1e-9) continue;
                const double py = (ymax_ - y) * scale_;
                line_px(Vec2(ox - tick, py), Vec2(ox + tick, py), half, it.stroke, false);
            }
            disc_px(Vec2(ox, oy), 3 * dpr_, it.stroke);
            break;
        }
        case Item::Polygon:
        case Item::Polyline: {
            std::vector<H> hs;
            for (const Vec2& p : it.pts) hs.push_back(to_pixel_h(it.m, p));
            if (it.type == Item::Polygon && it.has_fill && hs.size() >= 3) {
                fill_polygon_h(hs, it.fill);                                  // the w > 0 side
                std::vector<H> neg;
                for (const H& h : hs) neg.push_back(H{-h.x, -h.y, -h.w});
                fill_polygon_h(neg, it.fill);                                 // the w < 0 side, sign flipped
            }
            if (it.type == Item::Polyline || it.has_stroke) {
                const size_t n = hs.size();
                const size_t edges = it.closed ? n : n - 1;
                for (size_t i = 0; i < edges; ++i) segment_h(hs[i], hs[(i + 1) % n], half, it.stroke, it.dashed, !it.dashed);
            }
            break;
        }
        case Item::Point: {
            const Vec2 p((it.pts[0].x - xmin_) * scale_, (ymax_ - it.pts[0].y) * scale_);
            if (std::fabs(p.x) < 1e7 && std::fabs(p.y) < 1e7) disc_px(p, it.radius * dpr_, it.fill);
            break;
        }
        case Item::Ring: {
            const Vec2 p((it.pts[0].x - xmin_) * scale_, (ymax_ - it.pts[0].y) * scale_);
            if (std::fabs(p.x) < 1e7 && std::fabs(p.y) < 1e7) ring_px(p, it.radius * dpr_, half, it.stroke);
            break;
        }
        case Item::Arrow: {
            const Vec2 a((it.pts[0].x - xmin_) * scale_, (ymax_ - it.pts[0].y) * scale_);
            const Vec2 b((it.pts[1].x - xmin_) * scale_, (ymax_ - it.pts[1].y) * scale_);
            if (std::fabs(a.x) > 1e7 || std::fabs(a.y) > 1e7 || std::fabs(b.x) > 1e7 || std::fabs(b.y) > 1e7) break;
            const Vec2 d = b - a;
            const double len = std::sqrt(d.x * d.x + d.y * d.y);
            if (len < 1e-6) break;
            const Vec2 u = d / len, n(-u.y, u.x);
            const double head = std::min(len * 0.5, 6 * dpr_ + 4 * half), hw = head * 0.45;
            const Vec2 base = b - u * head;
            line_px(a, base + u * 0.5, half, it.stroke, false);
            triangle_px(b, base + n * hw, base - n * hw, it.stroke);
            break;
        }
    }
}

// ---- 5. Render and coordinate queries --------------------------------------------------------------
void Plot2D::fit_view() {
    const double rw = req_[1] - req_[0], rh = req_[3] - req_[2];
    scale_ = std::min(width_ / rw, height_ / rh);
    const double cx = 0.5 * (req_[0] + req_[1]), cy = 0.5 * (req_[2] + req_[3]);
    xmin_ = cx - 0.5 * width_ / scale_;
    xmax_ = cx + 0.5 * width_ / scale_;
    ymin_ = cy - 0.5 * height_ / scale_;
    ymax_ = cy + 0.5 * height_ / scale_;
}

bool Plot2D::render() {
    if (!ok()) return false;
    ctx_.make_current();
    fit_drawing_buffer(ctx_, width_, height_);
    dpr_ = emscripten_get_device_pixel_ratio();
    if (!(dpr_ > 0)) dpr_ = 1;
    fit_view();
    verts_.clear();
    for (const Item& it : items_) build(it);

    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glClearColor(background_[0], background_[1], background_[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(program_);
    glUniform2f(u_size_, static_cast<float>(width_), static_cast<float>(height_));
    glUniform1f(u_dash_, static_cast<float>(10 * dpr_));
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts_.size() * sizeof(float)), verts_.data(), GL_DYNAMIC_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(verts_.size() / 10));
    glBindVertexArray(0);
    return glGetError() == GL_NO_ERROR;
}

val Plot2D::worldToScreen(double x, double y) const {
    val o = val::object();
    o.set("x", (x - xmin_) * scale_ / dpr_);
    o.set("y", (ymax_ - y) * scale_ / dpr_);
    return o;
}

val Plot2D::screenToWorld(double px, double py) const {
    val o = val::object();
    o.set("x", xmin_ + px * dpr_ / scale_);
    o.set("y", ymax_ - py * dpr_ / scale_);
    return o;
}

val Plot2D::viewBounds() const {
    val o = val::object();
    o.set("xmin", xmin_); o.set("xmax", xmax_); o.set("ymin", ymin_); o.set("ymax", ymax_);
    o.set("width", width_); o.set("height", height_); o.set("pixelRatio", dpr_);
    return o;
}

}  // namespace tl::web

// ---- 6. Bindings -----------------------------------------------------------------------------------------
EMSCRIPTEN_BINDINGS(tl_plot2d) {
    using tl::web::Plot2D;
    emscripten::class_<Plot2D>("Plot2D")
        .constructor<std::string>()
        .function("ok", &Plot2D::ok)
        .function("contextLost", &Plot2D::contextLost)
        .function("error", &Plot2D::error)
        .function("destroy", &Plot2D::destroy)
        .function("setView", &Plot2D::setView)
        .function("setBackground", &Plot2D::setBackground)
        .function("clear", &Plot2D::clear)
        .function("addGrid", &Plot2D::addGrid)
        .function("addAxes", &Plot2D::addAxes)
        .function("addPolygon", &Plot2D::addPolygon)
        .function("addPolyline", &Plot2D::addPolyline)
        .function("addPoint", &Plot2D::addPoint)
        .function("addRing", &Plot2D::addRing)
        .function("addArrow", &Plot2D::addArrow)
        .function("render", &Plot2D::render)
        .function("worldToScreen", &Plot2D::worldToScreen)
        .function("screenToWorld", &Plot2D::screenToWorld)
        .function("viewBounds", &Plot2D::viewBounds);
}
