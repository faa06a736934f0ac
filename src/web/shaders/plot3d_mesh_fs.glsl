#version 300 es
// plot3d_mesh_fs.glsl — Plot3D: Lambert shading by one light fixed to the camera (above-left of the
// eye), both sides lit: the normal is turned towards the eye. u_lit = 0 draws the colour flat.
precision highp float;
in vec3 v_normal;
in vec3 v_view_pos;
uniform vec4 u_color;        // straight RGBA
uniform float u_lit;
uniform float u_ortho;       // 1: orthographic (the eye direction is -z everywhere)
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = u_ortho > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-v_view_pos);
  if (dot(n, to_eye) < 0.0) n = -n;
  vec3 l = normalize(vec3(-0.35, 0.6, 0.72));
  float k = mix(1.0, 0.36 + 0.64 * max(dot(n, l), 0.0), u_lit);
  o_color = vec4(u_color.rgb * k, u_color.a);
}
