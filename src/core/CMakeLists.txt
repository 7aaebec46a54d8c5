# The portable core: geometry, connectivity, normals, OBJ I/O. No GL, no UI.
add_library(ddg_core STATIC
  analysis.cpp
  geometry.cpp
  mesh.cpp
  normals.cpp
  obj_io.cpp
  shapes.cpp
  study.cpp
  surfaces.cpp
  tessellation.cpp
)
target_include_directories(ddg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddg_core PUBLIC nl_thirdparty)
target_compile_options(ddg_core PRIVATE ${NL_WARNINGS})
