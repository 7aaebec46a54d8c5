# The portable core: geometry, connectivity, normals, OBJ I/O. No GL, no UI.
set(NL_CORE_SOURCES
  analysis.cpp
  bench.cpp
  decimal.cpp
  geometry.cpp
  json.cpp
  mesh.cpp
  normals.cpp
  normals_kernel.cpp
  normals_pass.cpp
  obj_io.cpp
  ray_cast.cpp
  shapes.cpp
  study.cpp
  surfaces.cpp
  tessellation.cpp
)
# The core library `name`: built once natively; in WebAssembly twice, one thread (ddg_core) and with
# pthreads (ddg_core_threads), which only a cross-origin isolated page can run (see src/web/).
function(nl_core_library name)
  add_library(${name} STATIC ${NL_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC nl_thirdparty)
  target_compile_options(${name} PRIVATE ${NL_WARNINGS})
  # No code here traps on floating-point exceptions or reads errno; saying so lets the compiler turn
  # the kernels' selects (degenerate faces, angleOf's octants) into vector blends and sqrt into one
  # instruction without a libm fallback. Results are unchanged (IEEE operations, no reassociation).
  target_compile_options(${name} PRIVATE -fno-trapping-math -fno-math-errno)
  # No fused multiply-adds either: GCC contracts a * b + c into one where the target has FMA (the
  # AVX-512 clone of the kernels does), which rounds once instead of twice: the kernels' vector and
  # one-face code, and every machine, must agree to the bit.
  target_compile_options(${name} PRIVATE -ffp-contract=off)
  if(NOT NL_KERNEL_CLONES)
    target_compile_definitions(${name} PRIVATE NL_NO_KERNEL_CLONES)
  endif()
  if(EMSCRIPTEN)
    # WASM SIMD (128-bit: two doubles) for the same vectorised loops; NL_CORE_OPT (e.g. -O3) overrides
    # the build's optimisation for the core alone, where the rest is built for size.
    target_compile_options(${name} PUBLIC -msimd128)
    if(NL_CORE_OPT)
      target_compile_options(${name} PRIVATE ${NL_CORE_OPT})
    endif()
  else()
    find_package(Threads REQUIRED)
    target_link_libraries(${name} PUBLIC Threads::Threads)
  endif()
endfunction()

nl_core_library(ddg_core)
if(EMSCRIPTEN)
  # Every object of a pthreads module must be compiled with -pthread (shared memory, atomics). The
  # pass takes at most NL_WASM_THREADS threads there, its workers started with the module (one asked
  # for later would start only after the call that joins it had returned).
  set(NL_WASM_THREADS 2)
  math(EXPR NL_WASM_WORKERS "${NL_WASM_THREADS} - 1")
  nl_core_library(ddg_core_threads)
  target_compile_options(ddg_core_threads PUBLIC -pthread)
  target_compile_definitions(ddg_core_threads PUBLIC NL_WASM_THREADS=${NL_WASM_THREADS})
  target_link_options(ddg_core_threads PUBLIC -pthread -sPTHREAD_POOL_SIZE=${NL_WASM_WORKERS} -Wno-pthreads-mem-growth)
endif()

# Out of memory on demand (allocation_failure.h), linked only by the programs that test it: the app
# (normalsLab.failAllocation, for the browser test) and out_of_memory_tests.
add_library(nl_allocation_failure OBJECT allocation_failure.cpp)
target_include_directories(nl_allocation_failure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(nl_allocation_failure PRIVATE ${NL_WARNINGS})
if(EMSCRIPTEN)
  add_library(nl_allocation_failure_threads OBJECT allocation_failure.cpp)
  target_include_directories(nl_allocation_failure_threads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(nl_allocation_failure_threads PRIVATE ${NL_WARNINGS} -pthread)
endif()
