# The app's model: the document shown, its edits, links and exercises. Links only the core; no GL,
# ImGui, GLFW or Emscripten header (tests/CMakeLists.txt checks), so it is tested natively.
set(NL_LAB_SOURCES demonstrations.cpp document.cpp edits.cpp exercises.cpp file_load.cpp glyphs.cpp heatmap.cpp link.cpp mesh_id.cpp palette.cpp ranking.cpp screen.cpp text.cpp
                    view.cpp)
function(nl_lab_library name core)
  add_library(${name} STATIC ${NL_LAB_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${core})
  target_compile_options(${name} PRIVATE ${NL_WARNINGS})
endfunction()
nl_lab_library(ddg_lab ddg_core)
if(EMSCRIPTEN)
  nl_lab_library(ddg_lab_threads ddg_core_threads)
endif()
