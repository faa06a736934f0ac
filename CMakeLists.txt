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
file(GLOB_RECURSE TL_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/core/*.cpp")
add_library(tlcore STATIC ${TL_CORE_SOURCES})
target_include_directories(tlcore PUBLIC "${CMAKE_SOURCE_DIR}/src/core")
target_include_directories(tlcore SYSTEM PUBLIC "${TL_SYSINC}")
target_compile_definitions(tlcore PUBLIC GLM_FORCE_CTOR_INIT)
# Same bits natively and in wasm for + - * /: no fused multiply-add.
target_compile_options(tlcore PUBLIC -ffp-contract=off -Wall -Wextra)

if(EMSCRIPTEN)
  # wasm SIMD128 for the chaos engine's vector lanes (chaos.cpp); Chromium has shipped it since 91
  target_compile_options(tlcore PRIVATE -msimd128)
  # Size: the page loads one module for every figure (budget 300 KiB gzipped). Only the chaos
  # engine, the tone mapping, the deterministic rasterizer and the cube mesh are hot; the rest is
  # compiled for size.
  foreach(src IN LISTS TL_CORE_SOURCES)
    get_filename_component(name "${src}" NAME_WE)
    if(NOT name MATCHES "^(chaos|tonemap|hutchinson|cube_mesh)$")
      set_source_files_properties("${src}" PROPERTIES COMPILE_OPTIONS "-Os")
    endif()
  endforeach()
  add_subdirectory(src/web)
else()
  add_subdirectory(src/cli)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
