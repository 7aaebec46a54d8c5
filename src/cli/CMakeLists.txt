add_executable(normals-lab main.cpp)
target_compile_options(normals-lab PRIVATE ${NL_WARNINGS})
if(EMSCRIPTEN)
  # node build/web/bin/normals-lab.js …: the real file system, the exit status, room for large meshes;
  # pthreads (node has shared memory everywhere), so that `bench --threads 2` runs on two.
  target_link_libraries(normals-lab PRIVATE ddg_core_threads)
  target_link_options(normals-lab PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sMAXIMUM_MEMORY=4GB)
else()
  target_link_libraries(normals-lab PRIVATE ddg_core)
endif()
