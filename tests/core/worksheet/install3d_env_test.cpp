// install3d_env_test.cpp — the worksheet tests run with the 3D engine installed (as the CLI and the 3D wasm
// module do): a GoogleTest global environment calls install_3d() before any test. model3d_test.cpp
// uninstalls it for the tests of a program without it.
#include <gtest/gtest.h>

#include "worksheet/space3d.hpp"

namespace t_install3d_env_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)

namespace {
class Install3d : public ::testing::Environment {
public:
    void SetUp() override { tl::ws::install_3d(); }
};
[[maybe_unused]] ::testing::Environment* const kInstall3d = ::testing::AddGlobalTestEnvironment(new Install3d);
}  // namespace
}  // namespace t_install3d_env_test
