#version 300 es
// plot3d_line_fs.glsl — Plot3D: the antialiased edge of a wide line (distance across) or a disc.
precision highp float;
in vec2 v_local;
flat in vec2 v_param;
in vec4 v_color;
out vec4 o_color;
void main() {
  float d = v_param.y > 0.5 ? length(v_local) - v_param.x : abs(v_local.x) - v_param.x;
  float a = clamp(0.5 - d, 0.0, 1.0);
  if (a <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * a);
}
