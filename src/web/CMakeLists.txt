# src/web — the only emscripten code: embind bindings and the WebGL2 renderer.
# Output: transformlab.mjs + transformlab.wasm, staged with web/, worksheets/ into ${CMAKE_BINARY_DIR}/site.

# Shaders stay as .glsl files beside the renderer; they are embedded into a generated header.
file(GLOB TL_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl")
set(TL_SHADER_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.hpp")
add_custom_command(
  OUTPUT "${TL_SHADER_HEADER}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${TL_SHADER_HEADER} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -P "${CMAKE_SOURCE_DIR}/tools/embed_glsl.cmake"
  DEPENDS ${TL_SHADERS} "${CMAKE_SOURCE_DIR}/tools/embed_glsl.cmake"
  COMMENT "Embedding GLSL shaders")

file(GLOB TL_WEB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(transformlab_wasm ${TL_WEB_SOURCES} "${TL_SHADER_HEADER}")
set_target_properties(transformlab_wasm PROPERTIES OUTPUT_NAME transformlab SUFFIX ".mjs")
target_include_directories(transformlab_wasm PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(transformlab_wasm PRIVATE tlcore)
target_compile_options(transformlab_wasm PRIVATE -Os)   # bindings and renderers marshal: size over speed (the hot loops are tlcore_hot, -O3)
target_link_options(transformlab_wasm PRIVATE
  --bind -O3
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createTransformlab
  -sENVIRONMENT=web,worker
  -sDYNAMIC_EXECUTION=0            # no new Function/eval: runs under the page's strict CSP
  -sALLOW_MEMORY_GROWTH=1
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sFILESYSTEM=0
  -sEXPORTED_RUNTIME_METHODS=[]
  -sTOTAL_STACK=1048576)

# Stage one servable folder: web/ + the module + worksheets/ (relative URLs only).
set(TL_SITE "${CMAKE_BINARY_DIR}/site")
add_custom_target(site ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TL_SITE}"
  # js/ afresh: a module moved or deleted in web/js must not linger in the site
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${TL_SITE}/js"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${CMAKE_SOURCE_DIR}/web" "${TL_SITE}"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${CMAKE_SOURCE_DIR}/worksheets" "${TL_SITE}/worksheets"
  COMMAND ${CMAKE_COMMAND} -E copy "$<TARGET_FILE_DIR:transformlab_wasm>/transformlab.mjs"
          "$<TARGET_FILE_DIR:transformlab_wasm>/transformlab.wasm" "${TL_SITE}/"
  DEPENDS transformlab_wasm
  COMMENT "Staging the site in ${TL_SITE}")
