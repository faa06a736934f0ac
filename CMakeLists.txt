# transformlab — one CMake project, two builds from the same sources:
#   native (cmake -S . -B build):        core library, the `transformlab` tool, unit/CLI/browser tests
#   wasm   (emcmake cmake -S . -B build-wasm): core library + src/web bindings -> site/ (servable folder)
# Emscripten options live on the wasm target only, inside if(EMSCRIPTEN).
cmake_minimum_required(VERSION 3.20)
project(transformlab VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Sanitizer build (tools/build.sh asan, preset "asan"): AddressSanitizer + UndefinedBehaviorSanitizer in
# every native object and link, an undefined-behaviour report stops the program. tests/run.sh runs the
# unit and CLI tests on it; the fuzz targets (their own clang build) and browser tests are left out there.
# -g1 (line tables, after the Debug type's -g): a report's stack still names file and line, and the
# build takes about a tenth less CPU than with full debug information (tests/core/chaos_test.cpp: 20.6
# against 23.2 s).
option(TL_SANITIZE "build with -fsanitize=address,undefined (native only)" OFF)
if(TL_SANITIZE AND NOT EMSCRIPTEN)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Header-only libraries from Debian, reached through a folder of symlinks so that the wasm build
# never sees /usr/include itself (host libc headers break em++).
set(TL_SYSINC "${CMAKE_BINARY_DIR}/sysinc")
file(MAKE_DIRECTORY "${TL_SYSINC}")
foreach(lib glm nlohmann CLI stb)
  if(EXISTS "/usr/include/${lib}" AND NOT EXISTS "${TL_SYSINC}/${lib}")
    file(CREATE_LINK "/usr/include/${lib}" "${TL_SYSINC}/${lib}" SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS "${TL_SYSINC}/glm/glm.hpp")
  message(FATAL_ERROR "GLM not found in /usr/include/glm: run tools/bootstrap.sh")
endif()

# ---- core: pure C++ on GLM, no GL, no emscripten -------------------------------------------------
# Every .cpp under src/core (subfolders included) is part of the core. The hot ones — the chaos engine,
# the tone mapping, the deterministic rasterizer, the cube mesh — form their own object library,
# tlcore_hot, so that the wasm build can compile the rest for size (see below) without naming files
# by pattern; tlcore holds both (the objects of tlcore_hot are linked into it).
file(GLOB_RECURSE TL_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/core/*.cpp")
set(TL_CORE_HOT_SOURCES
  "${CMAKE_SOURCE_DIR}/src/core/chaos.cpp" "${CMAKE_SOURCE_DIR}/src/core/tonemap.cpp"
  "${CMAKE_SOURCE_DIR}/src/core/hutchinson.cpp" "${CMAKE_SOURCE_DIR}/src/core/cube_mesh.cpp")
list(REMOVE_ITEM TL_CORE_SOURCES ${TL_CORE_HOT_SOURCES})

# What compiling against the core's headers needs (PUBLIC: every user of tlcore gets it).
add_library(tlcore_usage INTERFACE)
target_include_directories(tlcore_usage INTERFACE "${CMAKE_SOURCE_DIR}/src/core")
target_include_directories(tlcore_usage SYSTEM INTERFACE "${TL_SYSINC}")
target_compile_definitions(tlcore_usage INTERFACE GLM_FORCE_CTOR_INIT)
# Same bits natively and in wasm for + - * /: no fused multiply-add. This is about results, so it holds
# for everything that includes the core's headers (inline arithmetic), not only the core's own objects.
target_compile_options(tlcore_usage INTERFACE -ffp-contract=off)

add_library(tlcore_hot OBJECT ${TL_CORE_HOT_SOURCES})
add_library(tlcore STATIC ${TL_CORE_SOURCES} $<TARGET_OBJECTS:tlcore_hot>)
# Natively the core is a unity build (8 sources per translation unit: the GLM and nlohmann-json
# headers and templates once per batch). No two core sources define the same name at namespace scope,
# even in an unnamed namespace; shared helpers live in headers (numbers.hpp, report2d.hpp's
# field_error_json, viewing_report.hpp's vec_json, render.hpp's rendered_text). The wasm build keeps one
# object per source: its size budget is measured against that.
if(NOT EMSCRIPTEN)
  set_target_properties(tlcore tlcore_hot PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
target_link_libraries(tlcore_hot PUBLIC tlcore_usage)
target_link_libraries(tlcore PUBLIC tlcore_usage)
foreach(t tlcore tlcore_hot)
  # warnings are the core's own business: its users choose their own
  target_compile_options(${t} PRIVATE -Wall -Wextra)
  # wasm SIMD128 for the chaos engine's vector lanes (chaos.cpp); Chromium has shipped it since 91
  if(EMSCRIPTEN)
    target_compile_options(${t} PRIVATE -msimd128)
  endif()
endforeach()

if(EMSCRIPTEN)
  # Size: the page loads one module for every figure (budget 300 KiB gzipped, e2e.size-budget). Only
  # tlcore_hot is hot; the rest of the core is compiled for size (-Os after the build type's -O3 wins).
  target_compile_options(tlcore PRIVATE -Os)
  add_subdirectory(src/web)
else()
  add_subdirectory(src/cli)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
