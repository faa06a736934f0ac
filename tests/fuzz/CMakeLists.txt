# tests/fuzz — libFuzzer targets. Tests: fuzz.<name> runs it for a fixed short time; fuzz.<name>.regressions
# replays every input in <name>_regressions/ (inputs that once crashed it, plus seeds).
#
# The core these targets link is the core itself, not a hand-kept list: the sources are read from the
# core targets' SOURCES properties (tlcore and its hot object library tlcore_hot, both filled from the
# one GLOB_RECURSE in the top CMakeLists.txt). The objects cannot be shared with tlcore: the project's
# native compiler is g++, and libFuzzer with ASan/UBSan needs clang's instrumentation in every object.
# So the core is compiled once more here by /usr/bin/clang++, in unity batches, into an archive (only
# the members a target needs are linked), with depfiles so a header change rebuilds what includes it.
if(TL_SANITIZE)
  return()   # the sanitizer build (tools/build.sh asan) runs the unit and CLI tests only
endif()
find_program(TL_CLANGXX NAMES clang++ clang++-14 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TL_CLANGXX)
  message(WARNING "clang++ not found: fuzz targets are not built (install clang)")
  return()
endif()
set(TL_FUZZ_TIME 20 CACHE STRING "seconds each fuzz target runs in ctest")
# a fixed seed: the run in ctest explores the same inputs each time (a red CI is reproducible); set another to explore
set(TL_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the ctest runs")

get_target_property(core_sources tlcore SOURCES)
get_target_property(hot_sources tlcore_hot SOURCES)
list(FILTER core_sources INCLUDE REGEX "\\.cpp$")   # drops tlcore's $<TARGET_OBJECTS:tlcore_hot> entry
list(FILTER hot_sources INCLUDE REGEX "\\.cpp$")

# the core's usage requirements (tlcore_usage) spelled for a plain clang++ command line.
# -gline-tables-only: a crash report's stack still names file:line:column, and the core compiles in
# about a sixth less CPU than with full debug information (src/core/worksheet/model.cpp: 34.2 against 41.0 s)
set(TL_FUZZ_FLAGS -std=c++17 -O1 -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -ffp-contract=off -DGLM_FORCE_CTOR_INIT -I "${CMAKE_SOURCE_DIR}/src/core" -isystem "${TL_SYSINC}")

# As natively (the top CMakeLists.txt), the core is compiled in unity batches of 8 sources: a generated
# objects/unity_<k>.cpp includes them (rewritten only when the list changes), the hot sources in batches
# of their own as tlcore_hot is.
set(core_objects "")
set(batch_index 0)
function(tl_fuzz_unity_batches)
  set(batch "")
  set(all ${ARGN})
  list(LENGTH all n)
  set(k 0)
  foreach(src ${all})
    list(APPEND batch "${src}")
    math(EXPR k "${k} + 1")
    list(LENGTH batch len)
    if(len EQUAL 8 OR k EQUAL n)
      set(unity "${CMAKE_CURRENT_BINARY_DIR}/objects/unity_${batch_index}.cpp")
      set(obj "${unity}.o")
      set(content "")
      foreach(b ${batch})
        string(APPEND content "#include \"${b}\"\n")
      endforeach()
      file(CONFIGURE OUTPUT "${unity}" CONTENT "${content}" @ONLY)
      add_custom_command(
        OUTPUT "${obj}"
        COMMAND "${TL_CLANGXX}" ${TL_FUZZ_FLAGS} -fsanitize=fuzzer-no-link -MD -MF "${obj}.d" -c "${unity}" -o "${obj}"
        DEPENDS "${unity}" ${batch}
        DEPFILE "${obj}.d"
        COMMENT "Compiling core batch ${batch_index} with clang++ for the fuzz targets"
        VERBATIM)
      list(APPEND core_objects "${obj}")
      math(EXPR batch_index "${batch_index} + 1")
      set(batch "")
    endif()
  endforeach()
  set(core_objects ${core_objects} PARENT_SCOPE)
  set(batch_index ${batch_index} PARENT_SCOPE)
endfunction()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/objects")
tl_fuzz_unity_batches(${core_sources})
tl_fuzz_unity_batches(${hot_sources})
set(core_archive "${CMAKE_CURRENT_BINARY_DIR}/libtlcore_fuzz.a")
add_custom_command(
  OUTPUT "${core_archive}"
  COMMAND ${CMAKE_COMMAND} -E rm -f "${core_archive}"
  COMMAND "${CMAKE_AR}" qc "${core_archive}" ${core_objects}
  COMMAND "${CMAKE_RANLIB}" "${core_archive}"
  DEPENDS ${core_objects}
  COMMENT "Archiving the clang-built core for the fuzz targets"
  VERBATIM)

foreach(src ${TL_FUZZERS})
  get_filename_component(name "${src}" NAME_WE)
  set(exe "${CMAKE_CURRENT_BINARY_DIR}/${name}.bin")
  add_custom_command(
    OUTPUT "${exe}"
    COMMAND "${TL_CLANGXX}" ${TL_FUZZ_FLAGS} -fsanitize=fuzzer "-DTL_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\""
            -MD -MF "${exe}.d" "${src}" "${core_archive}" -o "${exe}"
    DEPENDS "${src}" "${core_archive}"
    DEPFILE "${exe}.d"
    COMMENT "Building fuzz target ${name} with clang++ (libFuzzer + ASan + UBSan)"
    VERBATIM)
  add_custom_target(tl_${name} ALL DEPENDS "${exe}")
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus")
  set(regress "${CMAKE_CURRENT_SOURCE_DIR}/${name}_regressions")
  file(MAKE_DIRECTORY "${corpus}")
  # a fixed short run, seeded with the regression inputs (new finds go to the build-tree corpus)
  add_test(NAME "fuzz.${name}"
           COMMAND "${exe}" -max_total_time=${TL_FUZZ_TIME} -seed=${TL_FUZZ_SEED} -timeout=10 -rss_limit_mb=2048
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- "${corpus}" "${regress}")
  set_tests_properties("fuzz.${name}" PROPERTIES TIMEOUT 120 LABELS fuzz)
  # replay every regression input once (libFuzzer runs the files given on the command line)
  file(GLOB inputs CONFIGURE_DEPENDS "${regress}/*")
  if(inputs)
    add_test(NAME "fuzz.${name}.regressions" COMMAND "${exe}" ${inputs})
    set_tests_properties("fuzz.${name}.regressions" PROPERTIES TIMEOUT 60 LABELS fuzz)
  endif()
endforeach()
