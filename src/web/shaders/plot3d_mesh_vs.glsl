#version 300 es
// plot3d_mesh_vs.glsl — Plot3D: a built-in mesh (model coordinates) placed by its 4x4 model matrix and
// seen by the camera; the normal goes to view space for the lighting of plot3d_mesh_fs.glsl.
precision highp float;
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;        // model -> world
uniform mat4 u_view;         // world -> view
uniform mat4 u_proj;         // view -> clip (perspective or orthographic)
uniform mat3 u_normal;       // inverse transpose of the upper 3x3 of view * model
out vec3 v_normal;           // view space
out vec3 v_view_pos;
void main() {
  vec4 view = u_view * (u_model * vec4(a_pos, 1.0));
  v_view_pos = view.xyz;
  v_normal = u_normal * a_normal;
  gl_Position = u_proj * view;
}
