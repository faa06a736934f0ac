# src/web — the only emscripten code: embind bindings and the WebGL2 renderers.
# Output: transformlab.mjs + transformlab.wasm (the 2D figures, the IFS labs, the worksheets) and
# transformlab3d.mjs + transformlab3d.wasm (the 3D views and 3D worksheets, fetched only when one opens),
# staged with web/, worksheets/ into ${CMAKE_BINARY_DIR}/site.

# Shaders stay as .glsl files beside the renderer; they are embedded into a generated header.
file(GLOB TL_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl")
set(TL_SHADER_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.hpp")
add_custom_command(
  OUTPUT "${TL_SHADER_HEADER}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${TL_SHADER_HEADER} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -P "${CMAKE_SOURCE_DIR}/tools/embed_glsl.cmake"
  DEPENDS ${TL_SHADERS} "${CMAKE_SOURCE_DIR}/tools/embed_glsl.cmake"
  COMMENT "Embedding GLSL shaders")

# The 2D module: src/web/*.cpp only (not recursive: src/web/3d/ is the other module's).
file(GLOB TL_WEB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The 3D module: src/web/3d/*.cpp (the 3D bindings and the Plot3D renderer) and the shared pieces.
file(GLOB TL_WEB3D_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/3d/*.cpp")
list(APPEND TL_WEB3D_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/gl_util.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/bindings_core.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/bindings_worksheet.cpp")
add_executable(transformlab_wasm ${TL_WEB_SOURCES} "${TL_SHADER_HEADER}")
set_target_properties(transformlab_wasm PROPERTIES OUTPUT_NAME transformlab SUFFIX ".mjs")
add_executable(transformlab3d_wasm ${TL_WEB3D_SOURCES} "${TL_SHADER_HEADER}")
set_target_properties(transformlab3d_wasm PROPERTIES OUTPUT_NAME transformlab3d SUFFIX ".mjs")
target_include_directories(transformlab3d_wasm PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/3d")
set(TL_WEB_LINK_OPTIONS
  --bind -O3
  -sMODULARIZE=1 -sEXPORT_ES6=1
  -sENVIRONMENT=web,worker
  -sDYNAMIC_EXECUTION=0            # no new Function/eval: runs under the page's strict CSP
  -sALLOW_MEMORY_GROWTH=1
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sFILESYSTEM=0
  -sEXPORTED_RUNTIME_METHODS=[]
  -sTOTAL_STACK=1048576)
foreach(t transformlab_wasm transformlab3d_wasm)
  target_include_directories(${t} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated" "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${t} PRIVATE tlcore)
  target_compile_options(${t} PRIVATE -Os)   # bindings and renderers marshal: size over speed (the hot loops are tlcore_hot, -O3)
endforeach()
target_link_options(transformlab_wasm PRIVATE ${TL_WEB_LINK_OPTIONS} -sEXPORT_NAME=createTransformlab)
target_link_options(transformlab3d_wasm PRIVATE ${TL_WEB_LINK_OPTIONS} -sEXPORT_NAME=createTransformlab3d)

# Stage one servable folder: web/ + the module + worksheets/ (relative URLs only).
set(TL_SITE "${CMAKE_BINARY_DIR}/site")
add_custom_target(site ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TL_SITE}"
  # js/ afresh: a module moved or deleted in web/js must not linger in the site
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${TL_SITE}/js"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${CMAKE_SOURCE_DIR}/web" "${TL_SITE}"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${CMAKE_SOURCE_DIR}/worksheets" "${TL_SITE}/worksheets"
  COMMAND ${CMAKE_COMMAND} -E copy "$<TARGET_FILE_DIR:transformlab_wasm>/transformlab.mjs"
          "$<TARGET_FILE_DIR:transformlab_wasm>/transformlab.wasm"
          "$<TARGET_FILE_DIR:transformlab3d_wasm>/transformlab3d.mjs"
          "$<TARGET_FILE_DIR:transformlab3d_wasm>/transformlab3d.wasm" "${TL_SITE}/"
  DEPENDS transformlab_wasm transformlab3d_wasm
  COMMENT "Staging the site in ${TL_SITE}")
