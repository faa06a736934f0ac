// viewing_report.hpp — the JSON of the viewing core for the CLI, the worksheets and the figures (the same
// JSON everywhere; numbers are doubles, -0 written as 0, no NaN or infinity ever written; vectors as arrays):
//
//   trace_json(Trace) = {"stages": [{"name": "object"|"world"|"eye"|"clip", "vector": [x, y, z, w]}, ...],
//                        "divide": {"w": w, "side": "front"|"eye_plane"|"behind", "vanishes": bool,
//                                   "ndc": [x, y, z] | null (eye_plane / vanishes), "direction": [x, y, z] | null,
//                                   "inside": bool},
//                        "ndc": [x, y, z] | null, "window": [px, py, depth] | null (no viewport, or not in front),
//                        "notes": ["..."]}
//   viewport_json(vp) = {"x": x, "y": y, "width": w, "height": h, "y_axis": "up"}
//   ray_json(Ray) = {"origin": [x, y, z], "direction": [x, y, z]}
//   hit_json(optional<Hit>) = {"hit": false} | {"hit": true, "shape": "sphere", "index": i, "t": t, "point": [x, y, z]}
//   vanishing_json(VanishingPoint) = {"at_infinity": bool, "behind": bool, "homogeneous": [x, y, z, w],
//                        "ndc": [x, y] | null, "pixel": [x, y] | null, "ndc_direction": [x, y] | null,
//                        "pixel_direction": [x, y] | null}     (the points null at infinity, the directions otherwise)
//   horizon_json(Horizon) = {"at_infinity": bool, "ndc": line | null, "pixel": line | null}
//                        line = {"a": a, "b": b, "c": c, "point": [x, y], "direction": [x, y]}   (a x + b y + c = 0)
//   matrix_rows_json(M) = [[m00, m01, m02, m03], …, [m30, …, m33]]   (the 4 rows, as the core prints them)
//   depth_json(z_eye, n, f, kind) = {"z_eye": z, "z_ndc": z', "window_depth": (z' + 1)/2, "slope": dz_ndc/dz_eye,
//                        "eye_step_24bit": |dz_eye| of one 24-bit depth step, "projection": "perspective"|"orthographic"}
#pragma once
#include <nlohmann/json.hpp>

#include "picking.hpp"
#include "vanishing.hpp"
#include "viewing.hpp"

namespace tl::viewing {

nlohmann::json matrix_rows_json(const Mat4& m);   // the 4 rows of M, -0 as 0
nlohmann::json vec_json(Vec2 v);                  // [x, y], -0 as 0
nlohmann::json vec_json(Vec3 v);                  // [x, y, z], -0 as 0
nlohmann::json vec_json(Vec4 v);                  // [x, y, z, w], -0 as 0
nlohmann::json trace_json(const Trace& t);
nlohmann::json viewport_json(const Viewport& vp);
nlohmann::json ray_json(const Ray& r);
nlohmann::json hit_json(const std::optional<Hit>& h);
nlohmann::json vanishing_json(const VanishingPoint& v);
nlohmann::json horizon_json(const Horizon& h);
Result<nlohmann::json> depth_json(double z_eye, double n, double f, Projection kind = Projection::Perspective);

}  // namespace tl::viewing
