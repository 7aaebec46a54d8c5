cmake_minimum_required(VERSION 3.20)
project(NormalsLab VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(NL_BUILD_TESTS "Build the tests" ON)
option(NL_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
# OFF compiles the kernels for the baseline x86-64 only (two doubles a vector, as WebAssembly's
# SIMD128): the native side of a same-width comparison with the WASM build.
option(NL_KERNEL_CLONES "Compile the triangle kernels for AVX-512 and AVX2 too (x86-64, GCC)" ON)
set(NL_SHARED_MESHES "${CMAKE_SOURCE_DIR}/../shared/meshes" CACHE PATH "Real meshes for tests (not part of the project)")

# Third-party headers. Under Emscripten /usr/include must never be on the include path (glibc's
# headers would shadow the sysroot's), so GLM and tinyobjloader are reached through symlinks in a
# build-local folder, as system headers (GLM warns under C++20 otherwise).
add_library(nl_thirdparty INTERFACE)
if(EMSCRIPTEN)
  set(NL_SYSINC ${CMAKE_BINARY_DIR}/sysinc)
  file(MAKE_DIRECTORY ${NL_SYSINC})
  file(CREATE_LINK /usr/include/glm ${NL_SYSINC}/glm SYMBOLIC)
  file(CREATE_LINK /usr/include/tiny_obj_loader.h ${NL_SYSINC}/tiny_obj_loader.h SYMBOLIC)
  file(CREATE_LINK /usr/include/nlohmann ${NL_SYSINC}/nlohmann SYMBOLIC)
  target_include_directories(nl_thirdparty SYSTEM INTERFACE ${NL_SYSINC})
  # C++ exceptions carry the located input errors: on at compile and at link.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions -sALLOW_MEMORY_GROWTH=1)
else()
  find_package(glm REQUIRED)
  target_link_libraries(nl_thirdparty INTERFACE glm::glm)
endif()
target_compile_definitions(nl_thirdparty INTERFACE GLM_FORCE_XYZW_ONLY)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(NL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
endif()

add_subdirectory(src/core)
add_subdirectory(src/lab)
add_subdirectory(src/cli)  # under Emscripten too: node runs it, e.g. to compare the WASM kernels with native
if(EMSCRIPTEN)
  add_subdirectory(src/web)
else()
  if(NL_BUILD_TESTS)
    add_subdirectory(bench)
  endif()
endif()

if(NL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
