add_executable(normals-lab main.cpp)
target_link_libraries(normals-lab PRIVATE ddg_core)
target_compile_options(normals-lab PRIVATE ${NL_WARNINGS})
