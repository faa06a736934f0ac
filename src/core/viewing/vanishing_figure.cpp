// vanishing_figure.cpp — the numbers of #fig=vanishing; see vanishing_figure.hpp.
// Sections: 1. the scene and the presets, 2. the camera, 3. clipping and projecting segments, 4. the JSON.
#include "vanishing_figure.hpp"
#include "../numbers.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "../report2d.hpp"
#include "vanishing.hpp"
#include "viewing_report.hpp"

namespace tl::viewing {

using nlohmann::json;

namespace {
double rad(double deg) { return deg * kPi / 180.0; }
double nz(double v) { return no_negative_zero(v); }
}  // namespace

// ---- 1. The scene and the presets ----------------------------------------------------------------------
const std::vector<VanishingPreset>& vanishing_presets() {
    static const std::vector<VanishingPreset> p = {
        {"one", 0, 0, "One-point",
         "One-point perspective: the camera looks straight down the road (yaw 0°, pitch 0°). Only the lines along "
         "the road meet, at the middle of the horizon; the cross lines and the verticals are parallel to the image "
         "plane and stay parallel in the picture."},
        {"two", 35, 0, "Two-point",
         "Two-point perspective: the camera turns towards the building's corner (yaw 35°) but stays level. The lines "
         "along the road and the cross lines each meet at a vanishing point on the horizon; the verticals are still "
         "parallel to the image plane."},
        {"three", 35, 20, "Three-point",
         "Three-point perspective: the camera also tilts up (pitch 20°). No family is parallel to the image plane any "
         "more: the verticals meet too, at a third vanishing point far above the horizon."},
    };
    return p;
}

const std::vector<LineFamily>& vanishing_scene() {
    static const std::vector<LineFamily> fams = [] {
        LineFamily z{"z", "along the road", "the lines along the road", Vec3(0, 0, -1), {}};
        LineFamily x{"x", "across the road", "the lines across the road", Vec3(1, 0, 0), {}};
        LineFamily y{"y", "vertical", "the vertical lines", Vec3(0, 1, 0), {}};
        // the road: x in [-2, 2], from z = 4 (behind the eye) to z = -40; centre dashes 2 long every 4
        z.segments.push_back({Vec3(-2, 0, 4), Vec3(-2, 0, -40)});
        z.segments.push_back({Vec3(2, 0, 4), Vec3(2, 0, -40)});
        for (int k = 0; k < 10; ++k) z.segments.push_back({Vec3(0, 0, -1.0 - 4 * k), Vec3(0, 0, -3.0 - 4 * k)});
        // cross lines every 8 (a grid of road tiles)
        for (int k = 0; k <= 5; ++k) x.segments.push_back({Vec3(-2, 0, -8.0 * k), Vec3(2, 0, -8.0 * k)});
        // lamp posts on the left, 4 high, every 8
        for (int k = 0; k < 5; ++k) y.segments.push_back({Vec3(-3, 0, -4.0 - 8 * k), Vec3(-3, 4, -4.0 - 8 * k)});
        // the building: x in [4, 9], y in [0, 6], z in [-16, -8]; its 12 edges
        const double bx[2] = {4, 9}, by[2] = {0, 6}, bz[2] = {-16, -8};
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                x.segments.push_back({Vec3(bx[0], by[i], bz[j]), Vec3(bx[1], by[i], bz[j])});
                y.segments.push_back({Vec3(bx[i], by[0], bz[j]), Vec3(bx[i], by[1], bz[j])});
                z.segments.push_back({Vec3(bx[i], by[j], bz[1]), Vec3(bx[i], by[j], bz[0])});
            }
        return std::vector<LineFamily>{z, x, y};
    }();
    return fams;
}

// ---- 2. The camera -----------------------------------------------------------------------------------------
Mat4 vanishing_view(double yaw_deg, double pitch_deg) {
    const double y = rad(yaw_deg), p = rad(pitch_deg);
    const Vec3 dir(std::sin(y) * std::cos(p), std::sin(p), -std::cos(y) * std::cos(p));
    return *look_along(kVanishingEye, dir, Vec3(0, 1, 0));   // |pitch| <= 60: up is never along dir
}
Mat4 vanishing_projection() { return *perspective(kVanishingFovy, kVanishingAspect, kVanishingNear, kVanishingFar); }

// ---- 3. Clipping and projecting segments -------------------------------------------------------------------
namespace {
// Liang–Barsky: the part of a -> b inside |X|, |Y| <= h, or nothing.
std::optional<std::pair<Vec2, Vec2>> clip_box(Vec2 a, Vec2 b, double hx, double hy) {
    double t0 = 0, t1 = 1;
    const Vec2 d = b - a;
    const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x + hx, hx - a.x, a.y + hy, hy - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return std::nullopt;
            continue;
        }
        const double r = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, r);
        else t1 = std::min(t1, r);
        if (t0 > t1) return std::nullopt;
    }
    return std::make_pair(a + t0 * d, a + t1 * d);
}
// NDC (x, y) -> picture (aspect x, y)
Vec2 picture(Vec2 ndc) { return Vec2(kVanishingAspect * ndc.x, ndc.y); }
// The image of a world segment: clipped to the near plane (eye space) before the divide, then to the picture box.
std::optional<std::pair<Vec2, Vec2>> project_segment(const Mat4& V, const Mat4& P, Vec3 a, Vec3 b) {
    Vec4 ea = V * Vec4(a, 1.0), eb = V * Vec4(b, 1.0);
    const double zn = -kVanishingNear;
    if (ea.z > zn && eb.z > zn) return std::nullopt;   // wholly behind the near plane
    if (ea.z > zn) ea = eb + (ea - eb) * ((zn - eb.z) / (ea.z - eb.z));
    else if (eb.z > zn) eb = ea + (eb - ea) * ((zn - ea.z) / (eb.z - ea.z));
    const Vec4 ca = P * ea, cb = P * eb;   // w = -z_eye >= near > 0
    const Vec2 pa = picture(Vec2(ca.x / ca.w, ca.y / ca.w)), pb = picture(Vec2(cb.x / cb.w, cb.y / cb.w));
    return clip_box(pa, pb, kVanishingPictureClip, kVanishingPictureClip);
}
json seg_json(const std::pair<Vec2, Vec2>& s) { return json::array({nz(s.first.x), nz(s.first.y), nz(s.second.x), nz(s.second.y)}); }
bool in_frame(Vec2 p) { return std::fabs(p.x) <= kVanishingAspect + 1e-12 && std::fabs(p.y) <= 1 + 1e-12; }
}  // namespace

// ---- 4. The JSON -----------------------------------------------------------------------------------------
json vanishing_figure(double yaw, double pitch) {
    if (!std::isfinite(yaw) || std::fabs(yaw) > kVanishingMaxYaw)
        return field_error_json(Errc::Range, "yaw", "the yaw must be an angle from −180° to 180°");
    if (!std::isfinite(pitch) || std::fabs(pitch) > kVanishingMaxPitch)
        return field_error_json(Errc::Range, "pitch", "the pitch must be an angle from −60° to 60°");
    const Mat4 V = vanishing_view(yaw, pitch), P = vanishing_projection(), PV = P * V;
    const double yr = rad(yaw), pr = rad(pitch);
    json j;
    j["camera"] = {{"yaw", nz(yaw)},
                   {"pitch", nz(pitch)},
                   {"eye", vec_json(kVanishingEye)},
                   {"dir", vec_json(Vec3(std::sin(yr) * std::cos(pr), std::sin(pr), -std::cos(yr) * std::cos(pr)))},
                   {"up", vec_json(Vec3(0, 1, 0))},
                   {"fovy", kVanishingFovy},
                   {"aspect", kVanishingAspect},
                   {"near", kVanishingNear},
                   {"far", kVanishingFar}};
    {   // the corners of the viewing pyramid cut at kVanishingFrustumDraw in front of the eye (for the world view)
        const Vec3 u(at(V, 0, 0), at(V, 0, 1), at(V, 0, 2)), v(at(V, 1, 0), at(V, 1, 1), at(V, 1, 2)),
            w(at(V, 2, 0), at(V, 2, 1), at(V, 2, 2));
        const double L = kVanishingFrustumDraw, t = std::tan(rad(kVanishingFovy / 2));
        json corners = json::array();
        for (const auto& [sx, sy] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}})
            corners.push_back(vec_json(kVanishingEye + L * (-w + t * (sx * kVanishingAspect * u + sy * 1.0 * v))));
        j["camera"]["frustum"] = corners;
    }
    j["view"] = matrix_rows_json(V);
    j["projection"] = matrix_rows_json(P);
    j["frame"] = {{"half_width", kVanishingAspect}, {"half_height", 1.0}};
    json fams = json::array(), notes = json::array();
    std::vector<std::string> finite, infinite;
    for (const LineFamily& f : vanishing_scene()) {
        json fj;
        fj["key"] = f.key;
        fj["name"] = f.name;
        fj["d"] = vec_json(f.d);
        const VanishingPoint vp = *vanishing_point(f.d, PV);   // a perspective PV sends no direction to (0, 0, *, 0)
        json vj = vanishing_json(vp);
        std::optional<Vec2> vpic;
        if (vp.at_infinity) {
            const Vec2 dir = picture(vp.ndc_direction);
            vj["picture"] = nullptr;
            vj["picture_direction"] = vec_json(dir / glm::length(dir));
            vj["in_frame"] = false;
            infinite.push_back(f.key);
            notes.push_back(f.lines + " are parallel to the image plane (w = 0 for d): they stay parallel in "
                            "the picture, their vanishing point is at infinity");
        } else {
            vpic = picture(vp.ndc);
            vj["picture"] = vec_json(*vpic);
            vj["picture_direction"] = nullptr;
            vj["in_frame"] = in_frame(*vpic);
            finite.push_back(f.key);
            notes.push_back(f.lines + " meet at their vanishing point" +
                            (vp.behind ? " (d points behind the camera: this is the vanishing point of −d, the "
                                         "lines' visible halves run away from it)"
                                       : "") +
                            (in_frame(*vpic) ? "" : "; it is outside the frame: zoom out to see it"));
        }
        fj["vanishing"] = vj;
        json world = json::array(), segs = json::array(), rays = json::array();
        for (const auto& [a, b] : f.segments) {
            world.push_back({nz(a.x), nz(a.y), nz(a.z), nz(b.x), nz(b.y), nz(b.z)});
            const auto s = project_segment(V, P, a, b);
            if (!s) continue;
            segs.push_back(seg_json(*s));
            if (vpic) {
                const Vec2 near_end = glm::length(s->first - *vpic) < glm::length(s->second - *vpic) ? s->first : s->second;
                if (const auto r = clip_box(near_end, *vpic, kVanishingPictureClip, kVanishingPictureClip);
                    r && glm::length(r->second - r->first) > 1e-9)
                    rays.push_back(seg_json(*r));
            }
        }
        fj["world"] = world;
        fj["segments"] = segs;
        fj["rays"] = rays;
        fams.push_back(fj);
    }
    j["families"] = fams;
    j["family_notes"] = notes;
    const int n = static_cast<int>(finite.size());
    j["finite_count"] = n;
    auto list = [](const std::vector<std::string>& k) {
        std::string s;
        for (std::size_t i = 0; i < k.size(); ++i) s += (i ? (i + 1 == k.size() ? " and " : ", ") : "") + k[i];
        return s;
    };
    static const char* words[] = {"No", "One", "Two", "Three"};
    std::string ct = std::string(words[n]) + " finite vanishing point" + (n == 1 ? "" : "s");
    if (n) ct += " (the " + list(finite) + " famil" + (n == 1 ? "y" : "ies") + ")";
    if (!infinite.empty())
        ct += "; the " + list(infinite) + " famil" + (infinite.size() == 1 ? "y is" : "ies are") +
              " parallel to the image plane, so " + (infinite.size() == 1 ? "its" : "their") +
              " lines stay parallel in the picture and " + (infinite.size() == 1 ? "its" : "their") +
              " vanishing point is at infinity";
    j["count_text"] = ct + ".";
    j["preset"] = nullptr;
    j["preset_text"] = "";
    json pj = json::array();
    for (const VanishingPreset& p : vanishing_presets()) {
        pj.push_back({{"name", p.name}, {"yaw", p.yaw}, {"pitch", p.pitch}, {"label", p.label}, {"text", p.text}});
        if (std::fabs(yaw - p.yaw) < 1e-9 && std::fabs(pitch - p.pitch) < 1e-9) {
            j["preset"] = p.name;
            j["preset_text"] = p.text;
        }
    }
    j["presets"] = pj;
    // the horizon of the ground plane (normal +y): the line through the vanishing points of every horizontal direction
    const Horizon h = *horizon(Vec3(0, 1, 0), PV);
    json hj = horizon_json(h);
    hj["segment"] = nullptr;
    hj["in_frame"] = false;
    if (h.at_infinity) {
        hj["text"] = "the ground is parallel to the image plane: its horizon is at infinity";
    } else {
        // a x_ndc + b y_ndc + c = 0 in the picture: the point and the direction scaled by (aspect, 1)
        const Vec2 p0 = picture(h.ndc.point), dir = glm::normalize(picture(h.ndc.direction));
        const double L = 4 * kVanishingPictureClip;
        if (const auto s = clip_box(p0 - L * dir, p0 + L * dir, kVanishingPictureClip, kVanishingPictureClip)) {
            hj["segment"] = seg_json(*s);
            hj["in_frame"] = clip_box(s->first, s->second, kVanishingAspect, 1.0).has_value();
        }
        hj["text"] = std::string("the horizon of the ground (y = 0): the vanishing points of every horizontal direction lie on it") +
                     (hj["in_frame"].get<bool>() ? "" : "; it is outside the frame");
    }
    j["horizon"] = hj;
    return j;
}

}  // namespace tl::viewing
