#version 300 es
// plot3d_line_vs.glsl — Plot3D: lines and points with a width in pixels. WebGL2 draws GL_LINES one
// pixel wide, so every segment (a, b) is a quad of 6 vertices built here in screen space: both ends are
// projected (after clipping the segment to the part in front of the eye, w > eps), and the corner is
// pushed sideways by half the width plus 1 px for the antialiased edge, and past the ends by half the
// width (square caps, so the joints of a polyline have no gaps). A point is a square around a (= b);
// the fragment shader cuts the disc. Depth is the end's, pulled a little towards the eye so a line
// lying on a surface is not hidden by it.
precision highp float;
layout(location = 0) in vec3 a_a;        // segment start (world)
layout(location = 1) in vec3 a_b;        // segment end (world); a point: a = b
layout(location = 2) in vec2 a_corner;   // x: 0 at a, 1 at b; y: -1 / +1 across
layout(location = 3) in vec4 a_color;    // straight RGBA
layout(location = 4) in vec2 a_param;    // x: half width (line) or radius (point), drawing-buffer px; y: 0 line, 1 point
uniform mat4 u_view_proj;
uniform vec2 u_size;                     // drawing buffer, px
uniform float u_depth_bias;              // in NDC z
out vec2 v_local;                        // px from the centre line (x across) / from the point's centre
flat out vec2 v_param;
out vec4 v_color;
void main() {
  v_color = a_color;
  v_param = a_param;
  vec4 ca = u_view_proj * vec4(a_a, 1.0);
  vec4 cb = u_view_proj * vec4(a_b, 1.0);
  const float eps = 1e-5;
  if (ca.w < eps && cb.w < eps) { gl_Position = vec4(0.0, 0.0, 2.0, 1.0); v_local = vec2(0.0); return; }   // behind the eye
  if (ca.w < eps) ca = mix(ca, cb, (eps - ca.w) / (cb.w - ca.w));
  if (cb.w < eps) cb = mix(cb, ca, (eps - cb.w) / (ca.w - cb.w));
  vec2 half_size = 0.5 * u_size;
  vec2 sa = ca.xy / ca.w * half_size, sb = cb.xy / cb.w * half_size;   // px from the centre
  vec4 c = a_corner.x < 0.5 ? ca : cb;
  float h = a_param.x + 1.0;
  vec2 off;
  if (a_param.y > 0.5) {
    off = vec2(a_corner.x * 2.0 - 1.0, a_corner.y) * h;
    v_local = off;
  } else {
    vec2 d = sb - sa;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    off = nrm * (a_corner.y * h) + dir * ((a_corner.x * 2.0 - 1.0) * a_param.x);
    v_local = vec2(a_corner.y * h, 0.0);
  }
  gl_Position = vec4(c.xy + off / half_size * c.w, c.z - u_depth_bias * c.w, c.w);
}
