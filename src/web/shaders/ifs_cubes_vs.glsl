#version 300 es
// ifs_cubes_vs.glsl — deterministic level k of a 3D IFS as cubes: the visible surface of all the
// pieces (affine images of the attractor's box, so non-similar maps like the 3D fern give
// parallelepipeds), baked once by the core (cube_mesh) into one mesh in world coordinates.
// Colour from the piece's first map.
uniform mat4 u_view;
uniform mat4 u_proj;
layout(location = 0) in vec3 a_pos;         // world position
layout(location = 1) in float a_map;        // first map of the piece's word (colour)
out vec3 v_view_pos;
out vec3 v_colour;
vec3 hue(float h) {
    vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return mix(vec3(0.55), k, 0.6);
}
void main() {
    vec4 view = u_view * vec4(a_pos, 1.0);
    v_view_pos = view.xyz;
    v_colour = hue(fract(a_map * 0.61803398875));
    gl_Position = u_proj * view;
}
