# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): build/native/bin/normals_bench. Speed is
# measured here, never in tests. With Debian's libopenmesh-dev installed (optional, never needed by
# the tests: apt-get install libopenmesh-dev), the suite also times OpenMesh 9 on the same meshes.
find_package(benchmark REQUIRED)
add_executable(normals_bench normals_bench.cpp)
target_link_libraries(normals_bench PRIVATE ddg_core benchmark::benchmark)
find_package(OpenMesh QUIET)
if(OpenMesh_FOUND)
  target_link_libraries(normals_bench PRIVATE OpenMeshCore)
  target_compile_definitions(normals_bench PRIVATE NL_HAVE_OPENMESH _USE_MATH_DEFINES)
  message(STATUS "normals_bench: with the OpenMesh side-by-side")
endif()
