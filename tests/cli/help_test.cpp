// help_test.cpp — the tool starts, and an unknown subcommand is bad input (exit 2).
#include <gtest/gtest.h>
#include "cli_util.hpp"

namespace t_help_test {  // this file's own names: the test programs are unity builds (tests/CMakeLists.txt)
TEST(Cli, UnknownSubcommandExitsTwo) {
    auto r = tl::test::run_cli({"frobnicate"});
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(r.err.empty());
}
}  // namespace t_help_test
