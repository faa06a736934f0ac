# tests/ mirrors src/: core/ (GoogleTest unit tests), cli/ (the native tool, run as a process),
# e2e/ (browser tests in headless Chromium against the staged wasm site).
find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs' own code (the TEST bodies, gtest's macros) is compiled with -O1 in the Release
# build: -O3 on those big functions takes about twice as long to compile (tests/core/chaos_test.cpp:
# 10.2 s of CPU at -O3, 5.6 s at -O1) and gains nothing, since what they test — tlcore, the tool —
# keeps the build type's -O3. The sanitizer build compiles everything at -O1 already, so every test is
# known to pass at that level. TL_TEST_OPT= (empty) keeps the build type's flags.
# The test programs are unity builds: 16 test files per translation unit, so gtest's, GLM's and
# nlohmann-json's headers and templates are compiled once per batch, not once per file (8 worksheet
# test files: 18 s of CPU in one unit against 64 s apart). Each test file keeps its own names in a
# namespace named after it (t_<file>), so helpers of the same name in two files never meet, whatever
# batch they fall in; a new test file does the same.
set(TL_TEST_OPT "-O1" CACHE STRING "optimisation flag appended for the test programs' own sources (empty: the build type's)")
function(tl_test_program target)
  if(TL_TEST_OPT AND NOT TL_SANITIZE)
    target_compile_options(${target} PRIVATE ${TL_TEST_OPT})
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endfunction()

# ---- unit tests of the core --------------------------------------------------------------------
file(GLOB_RECURSE TL_CORE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp")
add_executable(tl_core_tests ${TL_CORE_TESTS})
target_link_libraries(tl_core_tests PRIVATE tlcore GTest::gtest_main)
tl_test_program(tl_core_tests)
target_compile_definitions(tl_core_tests PRIVATE TL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(tl_core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# ---- checks against shared real-world data that is not part of the project -------------------
# The course's shared data folder (real Fractint .ifs files, GPL) is read in place, never copied.
# It sits beside the checkout on the development machines; where it does not exist these checks
# are not built (the project-owned tests above cover the same file quirks everywhere).
set(TL_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "shared real-world data (../shared/data)")
if(EXISTS "${TL_SHARED_DATA_DIR}/ifs/id.ifs")
  add_executable(tl_shared_data_tests shared_data/real_ifs_files_test.cpp)
  target_link_libraries(tl_shared_data_tests PRIVATE tlcore GTest::gtest_main)
  tl_test_program(tl_shared_data_tests)
  target_include_directories(tl_shared_data_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/core")  # ifs_test_util.hpp
  target_compile_definitions(tl_shared_data_tests PRIVATE TL_SHARED_DATA_DIR="${TL_SHARED_DATA_DIR}"
                                                      TL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(tl_shared_data_tests TEST_PREFIX "shared_data." DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "No shared data at ${TL_SHARED_DATA_DIR}: the real-file .ifs checks are not built")
endif()

# ---- CLI tests: run the real binary, parse its output ------------------------------------------
file(GLOB TL_CLI_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp")
add_executable(tl_cli_tests ${TL_CLI_TESTS})
target_link_libraries(tl_cli_tests PRIVATE tlcore GTest::gtest_main)
tl_test_program(tl_cli_tests)
add_dependencies(tl_cli_tests transformlab)
target_compile_definitions(tl_cli_tests PRIVATE
  TL_BINARY="$<TARGET_FILE:transformlab>" TL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(tl_cli_tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60)

# ---- lint: no code reads the text of a message (codes and verdict fields instead) --------------
add_test(NAME lint.messages COMMAND "${CMAKE_SOURCE_DIR}/tools/lint-messages.sh")

# ---- fuzz targets (clang + libFuzzer), each run for a short fixed time ------------------------
file(GLOB TL_FUZZERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cpp")
if(TL_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- browser tests: playwright-core + /usr/bin/chromium against the staged site ---------------
# TL_SITE_DIR is the wasm build's site/ folder (tests/run.sh builds it first). Every spec is one
# ctest test; a missing site fails the tests rather than skipping them.
# The specs share one browser lane (RESOURCE_LOCK browser) and together take far longer than all
# other tests, so they are the run's critical path: a high COST makes ctest -j start them first (on
# a fresh clone there is no timing history yet; ctest uses COST until it has measured times of its own),
# and the unit, CLI, lint and fuzz tests run beside them on the other jobs instead of before them.
# e2e.bench reports throughput and frame rates: its COST is lower, so it runs last in the lane, when
# the other tests (the fuzzers above all) are done and its figures are not those of a shared machine.
set(TL_SITE_DIR "" CACHE PATH "staged wasm site (build-wasm/site) for the browser tests")
if(TL_SITE_DIR)
  find_program(NODE_EXE node REQUIRED)
  file(GLOB TL_E2E_SPECS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.spec.mjs")
  foreach(spec ${TL_E2E_SPECS})
    get_filename_component(name "${spec}" NAME_WE)
    add_test(NAME "e2e.${name}" COMMAND "${NODE_EXE}" --test "${spec}")
    set_tests_properties("e2e.${name}" PROPERTIES
      ENVIRONMENT "TL_SITE_DIR=${TL_SITE_DIR};TL_BINARY=$<TARGET_FILE:transformlab>;TL_SOURCE_DIR=${CMAKE_SOURCE_DIR};TL_ARTIFACTS=${CMAKE_BINARY_DIR}/e2e-artifacts"
      TIMEOUT 900 RESOURCE_LOCK browser LABELS browser)  # generous: SwiftShader on a busy 2-core CI machine
    if(name STREQUAL "bench")
      set_tests_properties("e2e.${name}" PROPERTIES COST 1)
    else()
      set_tests_properties("e2e.${name}" PROPERTIES COST 1000)
    endif()
  endforeach()
endif()
