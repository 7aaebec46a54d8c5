# The browser app: Dear ImGui (compiled from Debian's source package, unpacked by script/setup into
# .deps/imgui) on GLFW + WebGL2, linked with the core. Output: build/web/site/ (static files).
set(NL_IMGUI_DIR "${CMAKE_SOURCE_DIR}/.deps/imgui" CACHE PATH "Dear ImGui sources")
if(NOT EXISTS ${NL_IMGUI_DIR}/imgui.cpp)
  message(FATAL_ERROR "Dear ImGui sources not found in ${NL_IMGUI_DIR}: run script/setup")
endif()
foreach(imgui IN ITEMS imgui imgui_threads)
  add_library(${imgui} STATIC
    ${NL_IMGUI_DIR}/imgui.cpp ${NL_IMGUI_DIR}/imgui_draw.cpp ${NL_IMGUI_DIR}/imgui_tables.cpp ${NL_IMGUI_DIR}/imgui_widgets.cpp
    ${NL_IMGUI_DIR}/backends/imgui_impl_glfw.cpp ${NL_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp)
  target_include_directories(${imgui} SYSTEM PUBLIC ${NL_IMGUI_DIR} ${NL_IMGUI_DIR}/backends)
  # The test-engine hooks report each item's label and place (src/web/panel_items.cpp).
  target_compile_definitions(${imgui} PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_ENABLE_TEST_ENGINE)
endforeach()
target_compile_options(imgui_threads PUBLIC -pthread)

set(NL_SHADERS mesh.vert mesh.frag lines.vert lines.frag glyphs.vert)
set(NL_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/shaders.h)
string(REPLACE ";" "," NL_SHADER_LIST "${NL_SHADERS}")
list(TRANSFORM NL_SHADERS PREPEND ${CMAKE_SOURCE_DIR}/shaders/ OUTPUT_VARIABLE NL_SHADER_FILES)
add_custom_command(OUTPUT ${NL_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}/shaders -DNAMES=${NL_SHADER_LIST} -DOUT=${NL_SHADER_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${NL_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake)

set(NL_SITE ${CMAKE_BINARY_DIR}/site)
# The app twice: app.js on one thread, for any static host; app-threads.js with pthreads (the pass on
# two threads), which needs SharedArrayBuffer, so a page that is cross-origin isolated (served with
# COOP and COEP headers, as script/server does); the page's glue loads one (web/normals-lab.js).
# The panel's font, from Debian's fonts-dejavu-core (script/setup installs it), into the app's files.
set(NL_PANEL_FONT /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf CACHE FILEPATH "the panel's font")
if(NOT EXISTS ${NL_PANEL_FONT})
  message(FATAL_ERROR "the panel's font ${NL_PANEL_FONT} is missing: run script/setup (fonts-dejavu-core)")
endif()
set(NL_APP_LINK_OPTIONS
  --embed-file ${NL_PANEL_FONT}@/fonts/DejaVuSansMono.ttf
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sEXPORTED_FUNCTIONS=[_main,_malloc,_free,_nl_load_obj,_nl_begin_load,_nl_reading_progress,_nl_set_scheme,_nl_set_glyph_length,_nl_bench,_nl_load_shape,_nl_replay_edits,_nl_apply_hash,_nl_state,_nl_set_shipped,_nl_report_error,_nl_vertex_screen,_nl_vertex_position,_nl_face_vertices,_nl_face_degree,_nl_vertex_normal,_nl_move_vertex,_nl_undo,_nl_redo,_nl_flip_edges,_nl_retriangulate_region,_nl_scene_q_screen,_nl_fail_allocation,_nl_study,_nl_pinch,_nl_panel_item,_nl_reset,_nl_export,_nl_keep_picture]
  -sEXPORTED_RUNTIME_METHODS=[ccall,UTF8ToString,stringToUTF8,lengthBytesUTF8,HEAPU8,HEAPU32,HEAPF64])
set(NL_WEB_SOURCES app.cpp browser.cpp canvas_windows.cpp frame.cpp gpu_sync.cpp input.cpp js_api.cpp keys.cpp main.cpp panel.cpp panel_items.cpp picking.cpp renderer.cpp state_json.cpp widgets.cpp)
function(nl_app target output lab allocation imgui)
  add_executable(${target} ${NL_WEB_SOURCES} ${NL_SHADER_HEADER})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} RUNTIME_OUTPUT_DIRECTORY ${NL_SITE})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(${target} PRIVATE ${lab} ${allocation} ${imgui})
  target_compile_options(${target} PRIVATE ${NL_WARNINGS} -Wno-dollar-in-identifier-extension)  # EM_ASM uses $0
  target_link_options(${target} PRIVATE ${NL_APP_LINK_OPTIONS} ${ARGN})
  # Binaryen's size passes after the -O3 link: 2% smaller, the normals as fast (-Oz throughout made
  # the wasm 28% smaller and the normals five times slower: docs/speed.md, "The site's size").
  set(features --enable-simd --enable-bulk-memory --enable-sign-ext --enable-mutable-globals
               --enable-nontrapping-float-to-int)
  if(output MATCHES "threads")
    list(APPEND features --enable-threads)
  endif()
  add_custom_command(TARGET ${target} POST_BUILD COMMAND wasm-opt -Oz ${features} ${NL_SITE}/${output}.wasm -o ${NL_SITE}/${output}.wasm)
endfunction()
nl_app(normals_lab_app app ddg_lab nl_allocation_failure imgui -sENVIRONMENT=web)
# The pass's worker comes with ddg_core_threads; the heap's limit is given, as shared memory needs
# one: the 2 GiB that growth reaches by default.
nl_app(normals_lab_app_threads app-threads ddg_lab_threads nl_allocation_failure_threads imgui_threads
       -sENVIRONMENT=web,worker -sMAXIMUM_MEMORY=2GB)

# The page and its glue are copied beside app.js/app.wasm (the site is plain static files), and the
# teaching set into site/meshes/ with a list for the page's picker: each copy depends on its source,
# so that editing only the page (no relink of the app) still reaches the site.
file(GLOB NL_TEACHING_MESHES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/meshes/*.obj)
set(NL_MESH_NAMES "")
set(NL_SITE_FILES "")
foreach(source IN ITEMS ${CMAKE_SOURCE_DIR}/web/index.html ${CMAKE_SOURCE_DIR}/web/normals-lab.js ${CMAKE_SOURCE_DIR}/web/service-worker.js
                      ${CMAKE_SOURCE_DIR}/web/style.css LISTS NL_TEACHING_MESHES)
  get_filename_component(name ${source} NAME)
  if(name MATCHES "\\.obj$")
    list(APPEND NL_MESH_NAMES "\"${name}\"")
    set(copy ${NL_SITE}/meshes/${name})
  else()
    set(copy ${NL_SITE}/${name})
  endif()
  add_custom_command(OUTPUT ${copy} DEPENDS ${source} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy})
  list(APPEND NL_SITE_FILES ${copy})
endforeach()
add_custom_target(normals_lab_site ALL DEPENDS ${NL_SITE_FILES})
add_dependencies(normals_lab_app normals_lab_site)
add_dependencies(normals_lab_app_threads normals_lab_site)
list(JOIN NL_MESH_NAMES ", " NL_MESH_JSON)
file(WRITE ${NL_SITE}/meshes/index.json "[${NL_MESH_JSON}]\n")
