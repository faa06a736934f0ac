# tests/fuzz — libFuzzer targets. The project's native compiler is g++, so each fuzzer is compiled by a
# separate /usr/bin/clang++ invocation (-fsanitize=fuzzer,address) from its .cpp and the core sources
# it needs. Tests: fuzz.<name> runs it for a fixed short time; fuzz.<name>.regressions replays every
# input in <name>_regressions/ (inputs that once crashed it, plus seeds).
find_program(TL_CLANGXX NAMES clang++ clang++-14 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TL_CLANGXX)
  message(WARNING "clang++ not found: fuzz targets are not built (install clang)")
  return()
endif()
set(TL_FUZZ_TIME 20 CACHE STRING "seconds each fuzz target runs in ctest")

set(TL_FUZZ_CORE
  "${CMAKE_SOURCE_DIR}/src/core/ifs.cpp" "${CMAKE_SOURCE_DIR}/src/core/ifs_file.cpp"
  "${CMAKE_SOURCE_DIR}/src/core/chaos.cpp" "${CMAKE_SOURCE_DIR}/src/core/hutchinson.cpp"
  # display.cpp (messages' numbers) and what it spells numbers with (expr.cpp, which needs the 2D engine)
  "${CMAKE_SOURCE_DIR}/src/core/display.cpp" "${CMAKE_SOURCE_DIR}/src/core/expr.cpp"
  "${CMAKE_SOURCE_DIR}/src/core/transform2d.cpp" "${CMAKE_SOURCE_DIR}/src/core/classify.cpp"
  "${CMAKE_SOURCE_DIR}/src/core/decompose.cpp" "${CMAKE_SOURCE_DIR}/src/core/solve.cpp")

foreach(src ${TL_FUZZERS})
  get_filename_component(name "${src}" NAME_WE)
  set(exe "${CMAKE_CURRENT_BINARY_DIR}/${name}.bin")
  add_custom_command(
    OUTPUT "${exe}"
    COMMAND "${TL_CLANGXX}" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -ffp-contract=off -DGLM_FORCE_CTOR_INIT -I "${CMAKE_SOURCE_DIR}/src/core" -isystem "${TL_SYSINC}"
            "${src}" ${TL_FUZZ_CORE} -o "${exe}"
    DEPENDS "${src}" ${TL_FUZZ_CORE}
    COMMENT "Building fuzz target ${name} with clang++ (libFuzzer + ASan + UBSan)"
    VERBATIM)
  add_custom_target(tl_${name} ALL DEPENDS "${exe}")
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus")
  set(regress "${CMAKE_CURRENT_SOURCE_DIR}/${name}_regressions")
  file(MAKE_DIRECTORY "${corpus}")
  # a fixed short run, seeded with the regression inputs (new finds go to the build-tree corpus)
  add_test(NAME "fuzz.${name}"
           COMMAND "${exe}" -max_total_time=${TL_FUZZ_TIME} -timeout=10 -rss_limit_mb=2048
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- "${corpus}" "${regress}")
  set_tests_properties("fuzz.${name}" PROPERTIES TIMEOUT 120 LABELS fuzz)
  # replay every regression input once (libFuzzer runs the files given on the command line)
  file(GLOB inputs CONFIGURE_DEPENDS "${regress}/*")
  if(inputs)
    add_test(NAME "fuzz.${name}.regressions" COMMAND "${exe}" ${inputs})
    set_tests_properties("fuzz.${name}.regressions" PROPERTIES TIMEOUT 60 LABELS fuzz)
  endif()
endforeach()
