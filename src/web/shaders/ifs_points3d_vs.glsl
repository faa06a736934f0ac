#version 300 es
// ifs_points3d_vs.glsl — chaos-game points of a 3D IFS: position and the index of the map that
// produced the point (for colour), projected by the orbit camera's view-projection matrix.
// Depth cue: the colour darkens with the eye distance (clip w) across u_depth_range (the attractor's
// bounding sphere: near end full colour, far end dark), so with the depth test the front surface reads
// as bright and what lies deeper (a tunnel's walls) as darker.
uniform mat4 u_view_proj;
uniform float u_point_size;
uniform float u_map_count;
uniform vec2 u_depth_range;                 // eye distances of the sphere's front and back
layout(location = 0) in vec3 a_pos;
layout(location = 1) in float a_map;
out vec3 v_colour;
vec3 hue(float h) {
    vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return mix(vec3(0.35), k, 0.75);
}
void main() {
    gl_Position = u_view_proj * vec4(a_pos, 1.0);
    gl_PointSize = u_point_size;
    float t = clamp((gl_Position.w - u_depth_range.x) / (u_depth_range.y - u_depth_range.x), 0.0, 1.0);
    v_colour = mix(hue(fract(a_map * 0.61803398875)), vec3(0.55), 0.25) * (1.08 - 0.95 * sqrt(t));
}
