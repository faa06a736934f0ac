// meshes3d.hpp — the built-in meshes of Plot3D (plot3d.hpp), in model coordinates, as plain triangle
// lists (x, y, z, nx, ny, nz per vertex). Display geometry only: no transform logic lives here.
//   box       the cube [-0.5, 0.5]^3 (flat faces)
//   sphere    radius 1 about the origin (smooth)
//   cylinder  radius 1 about the z axis, z in [0, 1], with caps
//   cone      base radius 1 at z = 0, apex at z = 1, with its base
//   arrow     along +z from 0 to 1: a shaft (radius 0.025) and a head (radius 0.07, the last 0.18)
//   torus     in the xy plane (normal z): centre-line radius 1, tube radius 0.04
//   plane     a paper plane: nose at +x, wings in the xz plane (span z in [-0.5, 0.5]), a fin up +y;
//             no mirror symmetry but left/right, so its orientation reads at a glance with the fin
//   letterF   the letter F as a block: stem along +y (height 1), arms towards +x, depth 0.2 in z;
//             no symmetry at all: every rotation and every reflection shows
#pragma once
#include <string>
#include <vector>

namespace tl::web {

struct MeshRange {
    std::string kind;
    int first = 0;     // first vertex in the combined buffer
    int count = 0;     // vertices (a multiple of 3)
};

// All built-in meshes in one vertex array (6 floats per vertex) and where each one is.
void build_builtin_meshes(std::vector<float>& verts, std::vector<MeshRange>& ranges);

}  // namespace tl::web
