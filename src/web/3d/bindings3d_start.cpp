// bindings3d_start.cpp — what the 3D module (transformlab3d.wasm) does when it starts.
// The 3D worksheets (bindings_worksheet.cpp, shared with the 2D module) need the 3D space of the
// worksheet engine installed: tl::ws::install_3d() from src/core/worksheet/space3d.hpp, called once here
// as soon as that header is in the tree (the 2D module never calls it, so 2D sheets stay as they are).
#include <emscripten/bind.h>

#if __has_include("worksheet/space3d.hpp")
#include "worksheet/space3d.hpp"
#define TL_HAVE_SPACE3D 1
#endif

EMSCRIPTEN_BINDINGS(tl_3d_start) {
#ifdef TL_HAVE_SPACE3D
    tl::ws::install_3d();
#endif
}
