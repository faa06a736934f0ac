// ifs_renderer.hpp — WebGL2 renderers of the IFS lab (C++ on GLES3, shaders in shaders/ifs_*.glsl).
//
//   IfsImageRenderer  2D: the tone-mapped density image (computed by the core on the CPU) is
//                     uploaded as ONE texture and drawn as ONE quad. SwiftShader has no GPU, so we
//                     never draw millions of GL points per frame.
//   Ifs3dRenderer     3D: chaos-game points (one GL_POINTS draw of a static buffer, depth-tested and
//                     darkened with depth) or deterministic
//                     level-k cubes as ONE indexed draw of their visible surface (core cube_mesh:
//                     shared faces removed, grid cells merged; flat lighting from screen-space
//                     derivatives), seen by an orbit camera. Not an instanced draw of whole cubes:
//                     SwiftShader runs instanced draws instance by instance (Menger level 4: 0.2 fps).
// Both keep the GL objects of one canvas; errors (no WebGL2, shader failures) are strings.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <GLES3/gl3.h>

#include "cube_mesh.hpp"
#include "gl_util.hpp"

namespace tl::web {

// Draws an RGBA8 image (top row first) stretched over the whole canvas.
class IfsImageRenderer {
public:
    explicit IfsImageRenderer(const std::string& canvas_selector);
    ~IfsImageRenderer();
    IfsImageRenderer(const IfsImageRenderer&) = delete;
    IfsImageRenderer& operator=(const IfsImageRenderer&) = delete;

    bool ok() const { return program_ != 0; }
    const std::string& error() const { return error_; }
    // Resize the drawing buffer to the canvas' CSS size × dpr; the size the image should have.
    void fit(int& width, int& height);
    void upload(const std::uint8_t* rgba, int width, int height);  // replaces the texture
    void draw();                                                    // one quad
    bool context_lost() const { return watch_.lost(); }

private:
    void init_gl();                                                 // again after a context loss
    void upload_gl(const std::uint8_t* rgba, int width, int height);
    GlContext ctx_;
    ContextWatch watch_;
    std::vector<std::uint8_t> pixels_;   // the last image, to upload again after a context loss
    GLuint program_ = 0, texture_ = 0, vao_ = 0;
    GLint u_image_ = -1;
    int tex_w_ = 0, tex_h_ = 0, fb_w_ = 1, fb_h_ = 1, pixels_w_ = 0, pixels_h_ = 0;
    std::string error_;
};

class Ifs3dRenderer {
public:
    explicit Ifs3dRenderer(const std::string& canvas_selector);
    ~Ifs3dRenderer();
    Ifs3dRenderer(const Ifs3dRenderer&) = delete;
    Ifs3dRenderer& operator=(const Ifs3dRenderer&) = delete;

    bool ok() const { return points_program_ != 0 && cubes_program_ != 0; }
    const std::string& error() const { return error_; }
    void fit(int& width, int& height);
    // xyz + map index per point (4 floats each), uploaded once; drawn until replaced.
    void set_points(const std::vector<float>& xyzm, int map_count);
    // Mesh slot 0 (the chosen level) or 1 (one level coarser, drawn while the camera moves): x, y, z,
    // colour index per vertex and counter-clockwise (outward) triangles, from tl::CubeMesh.
    void set_mesh(int slot, const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices,
                  int map_count);
    void use_mesh(int slot) { active_ = slot == 1 ? 1 : 0; }
    int active_mesh() const { return active_; }
    // The index ranges of the active mesh to draw (tl::visible_ranges for the eye); all of it until set.
    void set_visible(std::vector<tl::IndexRange> ranges) { ranges_ = std::move(ranges); ranges_set_ = true; }
    void show_points(bool points) { show_points_ = points; }
    void set_point_size(float s) { point_size_ = s; }
    // The eye distances the attractor spans (its bounding sphere): points are darkened from the near
    // end (full colour) to the far end (ifs_points3d_vs.glsl), so depth reads and tunnels look deep.
    void set_depth_range(float near_d, float far_d) { depth_near_ = near_d; depth_far_ = far_d; }
    // Draw with column-major float matrices (GLM layout).
    void draw(const float* view, const float* proj);
    int point_count() const { return point_count_; }
    bool context_lost() const { return watch_.lost(); }

private:
    void init_gl();                      // programs, VAOs, buffers (again after a context loss)
    void upload_points();
    void upload_mesh(int slot);
    GlContext ctx_;
    ContextWatch watch_;
    // what was uploaded last, kept to upload again after a context loss, and the last camera
    std::vector<float> points_;
    std::vector<float> mesh_vertices_[2];
    std::vector<std::uint32_t> mesh_indices_[2];
    float last_view_[16] = {}, last_proj_[16] = {};
    bool drawn_ = false;
    GLuint points_program_ = 0, cubes_program_ = 0;
    GLuint points_vao_ = 0, points_vbo_ = 0;
    struct MeshSlot {
        GLuint vao = 0, vbo = 0, ebo = 0;
        int index_count = 0;
    };
    MeshSlot mesh_[2];
    int active_ = 0;
    GLint u_pts_vp_ = -1, u_pts_size_ = -1, u_pts_maps_ = -1, u_pts_depth_ = -1, u_cub_view_ = -1, u_cub_proj_ = -1;
    int point_count_ = 0, map_count_ = 1, fb_w_ = 1, fb_h_ = 1;
    bool show_points_ = true;
    std::vector<tl::IndexRange> ranges_;
    bool ranges_set_ = false;
    float point_size_ = 1.0f;
    float depth_near_ = 0.0f, depth_far_ = 1.0f;
    std::string error_;
};

}  // namespace tl::web
