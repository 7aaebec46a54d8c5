# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): build/native/bin/normals_bench. Speed is
# measured here, never in tests.
find_package(benchmark REQUIRED)
add_executable(normals_bench normals_bench.cpp)
target_link_libraries(normals_bench PRIVATE ddg_core benchmark::benchmark)
