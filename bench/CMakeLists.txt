# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): build/native/bin/normals_bench. Speed is
# measured here, never in tests. With Debian's libopenmesh-dev installed (optional, never needed by
# the tests: apt-get install libopenmesh-dev), the suite also times OpenMesh 9 on the same meshes;
# with libigl's headers (NL_LIBIGL_INCLUDE, by default ../shared/peers/libigl/include beside the
# checkout) and Debian's libeigen3-dev, libigl's per_vertex_normals too.
find_package(benchmark REQUIRED)
add_executable(normals_bench normals_bench.cpp)
target_link_libraries(normals_bench PRIVATE ddg_core benchmark::benchmark)
find_package(OpenMesh QUIET)
if(OpenMesh_FOUND)
  target_link_libraries(normals_bench PRIVATE OpenMeshCore)
  target_compile_definitions(normals_bench PRIVATE NL_HAVE_OPENMESH _USE_MATH_DEFINES)
  message(STATUS "normals_bench: with the OpenMesh side-by-side")
endif()
get_filename_component(NL_LIBIGL_BESIDE "${PROJECT_SOURCE_DIR}/../shared/peers/libigl/include" ABSOLUTE)
set(NL_LIBIGL_INCLUDE "${NL_LIBIGL_BESIDE}"
    CACHE PATH "libigl's include directory, for the benchmarks' side-by-side (optional)")
find_package(Eigen3 QUIET NO_MODULE)
if(Eigen3_FOUND AND EXISTS "${NL_LIBIGL_INCLUDE}/igl/per_vertex_normals.h")
  target_include_directories(normals_bench SYSTEM PRIVATE "${NL_LIBIGL_INCLUDE}")
  target_link_libraries(normals_bench PRIVATE Eigen3::Eigen)
  target_compile_definitions(normals_bench PRIVATE NL_HAVE_LIBIGL)
  message(STATUS "normals_bench: with the libigl side-by-side (${NL_LIBIGL_INCLUDE})")
endif()
