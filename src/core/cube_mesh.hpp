// cube_mesh.hpp — the pieces of a 3D IFS level as ONE triangle mesh of their visible surface.
//
// Level k of the deterministic algorithm is m^k affine images of a box (parallelepipeds). Drawn
// naively that is 12 triangles per piece, most of them hidden: in the Menger sponge two pieces
// that touch share a whole face, and such a face lies inside the solid. The mesh keeps only the
// faces no other piece covers exactly (opposite outward normals, same four corners), and where the
// faces are axis-aligned cells of one grid (Menger sponge, Sierpinski tetrahedron of cubes) it
// merges coplanar neighbours of one colour into rectangles (greedy meshing). The picture is the same
// as drawing every box. The axis-aligned quads are grouped by outward direction and sorted by
// their plane, so for a given eye the faces that point away from it form whole sub-ranges that are
// never sent to the GPU (visible_ranges): SwiftShader spends ~0.3 µs on every submitted triangle,
// culled or not. Menger level 4: 160,000 boxes = 1.92 M triangles drawn naively; the mesh has
// 336,384 visible faces merged into fewer quads, about half of them facing any one eye.
//
// Section index
//   1. The mesh (vertex layout for the WebGL2 renderer)
//   2. Building it from level pieces
//   3. The invariant box (the start shape whose level pieces touch exactly)
//   4. What one eye can see
//   5. The pieces of a cube level (the largest split first)
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hutchinson.hpp"
#include "ifs.hpp"

namespace tl {

// ---- 1. The mesh ---------------------------------------------------------------------------------
struct CubeMeshGroup {
    int axis = -1;                                       // 0, 1, 2: quads perpendicular to that axis; -1: any
    int side = 0;                                        // 1: outward +axis, 0: outward -axis
    size_t first_quad = 0, quads = 0;                    // quads [first_quad, first_quad + quads) of the mesh
    std::vector<double> planes;                          // per quad: its coordinate on `axis`, ascending for
                                                         // side 0 and descending for side 1 (near the eye first)
};
struct CubeMesh {
    std::vector<float> vertices;                         // x, y, z, colour index (first map) per vertex
    std::vector<uint32_t> indices;                       // triangles, counter-clockwise seen from outside
    size_t pieces = 0;                                   // boxes the mesh stands for
    size_t faces_total = 0;                              // 6 per piece with finite numbers (flat ones too)
    size_t faces_hidden = 0;                             // faces shared exactly by two pieces (removed)
    size_t faces_visible = 0;                            // faces_total - faces_hidden - degenerate ones
    size_t quads = 0;                                    // quads emitted after merging (== triangles / 2)
    std::vector<CubeMeshGroup> groups;                   // a partition of the quads, in index order
    size_t vertex_count() const { return vertices.size() / 4; }
    double area() const;                                 // total surface area of the quads (for tests)
};

// ---- 2. Building ---------------------------------------------------------------------------------
struct CubeMeshOptions {
    bool remove_shared = true;                           // drop faces two pieces share exactly
    bool merge = true;                                   // merge coplanar grid cells into rectangles
};
// The pieces' images of `box` (each piece maps x ↦ m x + t; box corner lo, edge lengths hi - lo),
// as a mesh. A degenerate piece (a flat or zero-volume image, e.g. the fern's stem map) keeps its
// faces of non-zero area; a piece reaching beyond ±kMaxMeshCoordinate (ifs_limits.hpp: the vertices are
// floats) or with numbers that are not finite is left out. Never fails: an empty piece list gives an empty mesh.
CubeMesh build_cube_mesh(const std::vector<LevelPiece>& pieces, const Bounds3& box,
                         const CubeMeshOptions& options = {});

// ---- 3. The invariant box --------------------------------------------------------------------------
// The fixed point of B ↦ bounding box of ∪ fᵢ(B), iterated from `start` (e.g. the chaos game's
// estimate): for axis-aligned similarities it is the attractor's exact bounding box ([0,1]³ for the
// Menger sponge), so neighbouring level pieces share whole faces. `start` itself when the iteration
// does not settle (a non-contractive IFS) or gives non-finite numbers.
Bounds3 invariant_box(const Ifs& ifs, const Bounds3& start, int max_iterations = 5000);
// The box the cubes start from: the invariant box when it confirms `estimate` (every face within
// tolerance × the estimate's diagonal), else `estimate`. Rotating maps (the 3D fern) inflate the
// box iteration far beyond the attractor; axis-aligned ones (Menger, tetrahedron) snap it exact.
Bounds3 cube_start_box(const Ifs& ifs, const Bounds3& estimate, double tolerance = 0.02);

// ---- 4. What one eye can see --------------------------------------------------------------------------
struct IndexRange {
    size_t first = 0, count = 0;                         // in indices (6 per quad)
};
// The index ranges to draw for a camera at `eye`: every quad of an axis group whose outward side
// faces the eye (plane strictly behind the eye along the axis), and every quad of the other groups.
// Adjacent ranges are joined. The rest face away and would be back-face culled anyway.
std::vector<IndexRange> visible_ranges(const CubeMesh& mesh, const glm::dvec3& eye);

// ---- 5. The pieces of a cube level ------------------------------------------------------------------------
// The m^k pieces the lab draws as "level k" cubes started from `box`. Where every map shrinks the box
// alike (Menger sponge, tetrahedron) they are exactly level_pieces(ifs, k) (same order). Where the maps
// shrink by different amounts, a fixed level leaves the slow map's piece huge: the 3D fern's frond
// map (0.85) keeps f₁⁷(box), a third of the whole fern, as one slab at its tip while the leaflet
// pieces are specks. So the pieces are made by splitting the largest one (the longest diagonal of its
// image of the box) into its m children f_w ∘ f_j, largest first, while the count stays at most m^k:
// the same number of pieces, a complete set of words (they still cover the attractor), each about
// the same size. Pieces whose image has no extent are not split. Errors as level_pieces() (cap, k < 0,
// no maps). A one-map IFS gives level_pieces().
Result<std::vector<LevelPiece>> cube_level_pieces(const Ifs& ifs, const Bounds3& box, int level,
                                                  size_t cap = kDefaultPieceCap);
// The longest diagonal of the piece's image of `box` (0 when not finite): the size cube_level_pieces splits by.
double piece_diameter(const IfsMap& map, const Bounds3& box);

}  // namespace tl
