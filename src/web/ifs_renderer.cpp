// ifs_renderer.cpp — see ifs_renderer.hpp.
#include "ifs_renderer.hpp"

#include <algorithm>

#include "shaders.hpp"

namespace tl::web {

// ---- IfsImageRenderer ----------------------------------------------------------------------------
IfsImageRenderer::IfsImageRenderer(const std::string& selector) {
    ctx_ = create_context(selector, false);
    if (!ctx_.ok()) { error_ = "WebGL2 is not available on " + selector; return; }
    init_gl();
    watch_.start(selector, [this] {   // context restored: new objects, the last image again, redraw
        program_ = texture_ = vao_ = 0;
        tex_w_ = tex_h_ = 0;
        error_.clear();
        init_gl();
        if (!pixels_.empty()) upload_gl(pixels_.data(), pixels_w_, pixels_h_);
        draw();
    });
}

void IfsImageRenderer::init_gl() {
    ctx_.make_current();
    program_ = make_program(shaders::ifs_quad_vs, shaders::ifs_quad_fs, error_);
    if (!program_) return;
    u_image_ = glGetUniformLocation(program_, "u_image");
    glGenVertexArrays(1, &vao_);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

IfsImageRenderer::~IfsImageRenderer() {
    watch_.stop();
    if (!ctx_.ok()) return;
    ctx_.make_current();
    if (texture_) glDeleteTextures(1, &texture_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (program_) glDeleteProgram(program_);
    destroy_context(ctx_);
}

void IfsImageRenderer::fit(int& width, int& height) {
    if (!ctx_.ok()) { width = height = 1; return; }
    fit_drawing_buffer(ctx_, fb_w_, fb_h_);
    width = fb_w_;
    height = fb_h_;
}

void IfsImageRenderer::upload(const std::uint8_t* rgba, int width, int height) {
    if (!ok() || width <= 0 || height <= 0 || !rgba) return;
    pixels_.assign(rgba, rgba + static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    pixels_w_ = width;
    pixels_h_ = height;
    upload_gl(rgba, width, height);
}

void IfsImageRenderer::upload_gl(const std::uint8_t* rgba, int width, int height) {
    if (!ok()) return;
    ctx_.make_current();
    glBindTexture(GL_TEXTURE_2D, texture_);
    if (width != tex_w_ || height != tex_h_) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        tex_w_ = width;
        tex_h_ = height;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    }
}

void IfsImageRenderer::draw() {
    if (!ok()) return;
    ctx_.make_current();
    glViewport(0, 0, fb_w_, fb_h_);
    glDisable(GL_DEPTH_TEST);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (tex_w_ == 0) return;
    glUseProgram(program_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(u_image_, 0);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
}

// ---- Ifs3dRenderer -------------------------------------------------------------------------------

Ifs3dRenderer::Ifs3dRenderer(const std::string& selector) {
    ctx_ = create_context(selector, true);
    if (!ctx_.ok()) { error_ = "WebGL2 is not available on " + selector; return; }
    init_gl();
    watch_.start(selector, [this] {   // context restored: new objects, the kept data again, redraw
        points_program_ = cubes_program_ = points_vao_ = points_vbo_ = 0;
        for (MeshSlot& m : mesh_) m = MeshSlot{};
        error_.clear();
        init_gl();
        upload_points();
        const bool had_ranges = ranges_set_;
        upload_mesh(0);
        upload_mesh(1);
        ranges_set_ = had_ranges;
        if (drawn_) draw(last_view_, last_proj_);
    });
}

void Ifs3dRenderer::init_gl() {
    ctx_.make_current();
    points_program_ = make_program(shaders::ifs_points3d_vs, shaders::ifs_points3d_fs, error_);
    cubes_program_ = make_program(shaders::ifs_cubes_vs, shaders::ifs_cubes_fs, error_);
    if (!points_program_ || !cubes_program_) return;
    u_pts_vp_ = glGetUniformLocation(points_program_, "u_view_proj");
    u_pts_size_ = glGetUniformLocation(points_program_, "u_point_size");
    u_pts_maps_ = glGetUniformLocation(points_program_, "u_map_count");
    u_pts_depth_ = glGetUniformLocation(points_program_, "u_depth_range");
    u_cub_view_ = glGetUniformLocation(cubes_program_, "u_view");
    u_cub_proj_ = glGetUniformLocation(cubes_program_, "u_proj");

    glGenVertexArrays(1, &points_vao_);
    glGenBuffers(1, &points_vbo_);
    glBindVertexArray(points_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, points_vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(12));

    for (MeshSlot& m : mesh_) {
        glGenVertexArrays(1, &m.vao);
        glGenBuffers(1, &m.vbo);
        glGenBuffers(1, &m.ebo);
        glBindVertexArray(m.vao);
        glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(0));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<void*>(12));
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    }
    glBindVertexArray(0);
}

Ifs3dRenderer::~Ifs3dRenderer() {
    watch_.stop();
    if (!ctx_.ok()) return;
    ctx_.make_current();
    GLuint buffers[5] = {points_vbo_, mesh_[0].vbo, mesh_[0].ebo, mesh_[1].vbo, mesh_[1].ebo};
    glDeleteBuffers(5, buffers);
    GLuint vaos[3] = {points_vao_, mesh_[0].vao, mesh_[1].vao};
    glDeleteVertexArrays(3, vaos);
    if (points_program_) glDeleteProgram(points_program_);
    if (cubes_program_) glDeleteProgram(cubes_program_);
    destroy_context(ctx_);
}

void Ifs3dRenderer::fit(int& width, int& height) {
    if (!ctx_.ok()) { width = height = 1; return; }
    fit_drawing_buffer(ctx_, fb_w_, fb_h_);
    width = fb_w_;
    height = fb_h_;
}

void Ifs3dRenderer::set_points(const std::vector<float>& xyzm, int map_count) {
    if (!ok()) return;
    points_ = xyzm;
    map_count_ = map_count > 0 ? map_count : 1;
    upload_points();
}

void Ifs3dRenderer::upload_points() {
    point_count_ = static_cast<int>(points_.size() / 4);
    if (!ok()) return;
    ctx_.make_current();
    glBindBuffer(GL_ARRAY_BUFFER, points_vbo_);
    glBufferData(GL_ARRAY_BUFFER, points_.size() * sizeof(float), points_.data(), GL_STATIC_DRAW);
}

void Ifs3dRenderer::set_mesh(int slot, const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices,
                             int map_count) {
    if (!ok()) return;
    const int k = slot == 1 ? 1 : 0;
    mesh_vertices_[k] = vertices;
    mesh_indices_[k] = indices;
    map_count_ = map_count > 0 ? map_count : 1;
    upload_mesh(k);
}

void Ifs3dRenderer::upload_mesh(int k) {
    MeshSlot& m = mesh_[k];
    const std::vector<float>& vertices = mesh_vertices_[k];
    const std::vector<std::uint32_t>& indices = mesh_indices_[k];
    m.index_count = static_cast<int>(indices.size());
    ranges_set_ = false;
    if (!ok()) return;
    ctx_.make_current();
    glBindVertexArray(m.vao);   // the element buffer binding belongs to the VAO
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t), indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
}

void Ifs3dRenderer::draw(const float* view, const float* proj) {
    if (!ok()) return;
    if (view != last_view_) std::copy(view, view + 16, last_view_);
    if (proj != last_proj_) std::copy(proj, proj + 16, last_proj_);
    drawn_ = true;
    ctx_.make_current();
    glViewport(0, 0, fb_w_, fb_h_);
    glClearColor(0.98f, 0.98f, 0.97f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (show_points_) {
        if (point_count_ == 0) return;
        float vp[16];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
                float s = 0;
                for (int k = 0; k < 4; ++k) s += proj[k * 4 + r] * view[c * 4 + k];
                vp[c * 4 + r] = s;
            }
        glUseProgram(points_program_);
        glUniformMatrix4fv(u_pts_vp_, 1, GL_FALSE, vp);
        glUniform1f(u_pts_size_, point_size_);
        glUniform1f(u_pts_maps_, static_cast<float>(map_count_));
        glUniform2f(u_pts_depth_, depth_near_, std::max(depth_far_, depth_near_ + 1e-6f));
        glBindVertexArray(points_vao_);
        glDrawArrays(GL_POINTS, 0, point_count_);
    } else {
        const MeshSlot& m = mesh_[active_];
        if (m.index_count == 0) return;
        glEnable(GL_CULL_FACE);                // the mesh is wound counter-clockwise seen from outside
        glCullFace(GL_BACK);
        glUseProgram(cubes_program_);
        glUniformMatrix4fv(u_cub_view_, 1, GL_FALSE, view);
        glUniformMatrix4fv(u_cub_proj_, 1, GL_FALSE, proj);
        glBindVertexArray(m.vao);
        if (!ranges_set_) {
            glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
        } else {
            for (const auto& r : ranges_) {   // a handful of draws: one per direction facing the eye
                if (r.first + r.count > static_cast<size_t>(m.index_count)) continue;
                glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(r.count), GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(r.first * sizeof(std::uint32_t)));
            }
        }
        glDisable(GL_CULL_FACE);
    }
    glBindVertexArray(0);
}

}  // namespace tl::web
