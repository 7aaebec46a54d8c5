# The core suite, with the lab's (src/lab, the app's model), runs natively and compiled to WASM under
# node (the web preset builds it; the native ctest runs it), so every run proves both portable.
set(NL_CORE_TESTS
  analysis_test.cpp
  bench_test.cpp
  angle_test.cpp
  corpus_test.cpp
  decimal_test.cpp
  fingerprint_test.cpp
  geometry_test.cpp
  homework_test.cpp
  json_test.cpp
  mesh_test.cpp
  normals_test.cpp
  obj_io_test.cpp
  ray_cast_test.cpp
  shared_meshes_test.cpp
  study_test.cpp
  surfaces_test.cpp
  tessellation_test.cpp
  lab/demonstrations_test.cpp
  lab/edits_test.cpp
  lab/exercises_test.cpp
  lab/link_test.cpp
  lab/mesh_id_test.cpp
  lab/ranking_test.cpp
  lab/view_test.cpp
)

if(EMSCRIPTEN)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(NL_GTEST_DIR /usr/src/googletest/googletest)  # Debian's googletest sources
  add_subdirectory(${NL_GTEST_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set(NL_GTEST gtest_main)
else()
  find_package(GTest REQUIRED)
  set(NL_GTEST GTest::gtest_main)
endif()

set(NL_CORE_TEST_DEFINITIONS NL_SHARED_MESHES="${NL_SHARED_MESHES}" NL_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus"
                              NL_LINK_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/lab/link_corpus.jsonl" NL_README="${CMAKE_SOURCE_DIR}/README.md")
add_executable(core_tests ${NL_CORE_TESTS})
target_link_libraries(core_tests PRIVATE ddg_lab ${NL_GTEST})
target_compile_definitions(core_tests PRIVATE ${NL_CORE_TEST_DEFINITIONS})
if(EMSCRIPTEN)
  # NODERAWFS: the tests read the real file system (test data, shared meshes) under node.
  target_link_options(core_tests PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1)
  # And with pthreads, as the app's app-threads.js runs the core: the pass on two threads, to the bit
  # (GoogleTest compiled in, with -pthread as every object of the module must be).
  add_executable(core_tests_threads ${NL_CORE_TESTS} ${NL_GTEST_DIR}/src/gtest-all.cc ${NL_GTEST_DIR}/src/gtest_main.cc)
  target_include_directories(core_tests_threads SYSTEM PRIVATE ${NL_GTEST_DIR}/include ${NL_GTEST_DIR})
  target_link_libraries(core_tests_threads PRIVATE ddg_lab_threads)
  target_compile_definitions(core_tests_threads PRIVATE ${NL_CORE_TEST_DEFINITIONS})
  target_link_options(core_tests_threads PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sMAXIMUM_MEMORY=2GB)
endif()

if(NOT EMSCRIPTEN)
  add_test(NAME core_tests COMMAND core_tests)
  # The panel's sentences in its font (Debian's fonts-dejavu-core; stb_truetype from ImGui's sources).
  set(NL_PANEL_FONT_FILE /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf)
  add_executable(panel_text_tests web/panel_text_test.cpp)
  target_include_directories(panel_text_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/web)
  target_include_directories(panel_text_tests SYSTEM PRIVATE ${CMAKE_SOURCE_DIR}/.deps/imgui)
  target_link_libraries(panel_text_tests PRIVATE ddg_lab ${NL_GTEST})
  target_compile_definitions(panel_text_tests PRIVATE NL_PANEL_FONT="${NL_PANEL_FONT_FILE}")
  add_test(NAME panel_text COMMAND panel_text_tests)
  # The core and the lab stay portable: no GL, ImGui, GLFW or Emscripten header in them.
  add_test(NAME layering COMMAND sh -c "! grep -rnE '#include *[<\"](GL|GLES[0-9]*|GLFW|emscripten|imgui)' ${CMAKE_SOURCE_DIR}/src/core ${CMAKE_SOURCE_DIR}/src/lab")
  # Again with the choices of two-double vectors (the baseline code's) on this machine's clone.
  add_test(NAME core_tests_two_lanes COMMAND core_tests)
  set_tests_properties(core_tests_two_lanes PROPERTIES ENVIRONMENT NL_TWO_LANES=1)

  set(NL_WASM_BUILD_DIR "${CMAKE_SOURCE_DIR}/build/web" CACHE PATH "Where the web preset builds (for the WASM test run)")
  add_test(NAME core_tests_wasm COMMAND node --no-experimental-fetch ${NL_WASM_BUILD_DIR}/bin/core_tests.js)
  add_test(NAME core_tests_wasm_threads COMMAND node --no-experimental-fetch ${NL_WASM_BUILD_DIR}/bin/core_tests_threads.js)

  # The same suites built by the sanitize preset (AddressSanitizer + UndefinedBehaviorSanitizer,
  # which stop at the first report), so every run of the tests also runs them clean.
  set(NL_SANITIZE_BUILD_DIR "${CMAKE_SOURCE_DIR}/build/sanitize" CACHE PATH "Where the sanitize preset builds")
  add_test(NAME core_tests_sanitized COMMAND ${NL_SANITIZE_BUILD_DIR}/bin/core_tests)
  add_test(NAME cli_tests_sanitized COMMAND ${NL_SANITIZE_BUILD_DIR}/bin/cli_tests)

  # The OBJ fuzzer (fuzz preset) for a bounded minute, seeded (the same inputs in order on every run),
  # from the checked-in seeds and the corpus; what
  # it finds is left in build/fuzz/work/ (crash-*), to become a corpus file and a fix.
  set(NL_FUZZ_BUILD_DIR "${CMAKE_SOURCE_DIR}/build/fuzz" CACHE PATH "Where the fuzz preset builds")
  add_test(NAME obj_fuzz COMMAND sh -c "mkdir -p ${NL_FUZZ_BUILD_DIR}/work && exec ${NL_FUZZ_BUILD_DIR}/bin/obj_fuzzer -seed=1 -max_total_time=60 -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${NL_FUZZ_BUILD_DIR}/work/ ${NL_FUZZ_BUILD_DIR}/work ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus")

  add_executable(out_of_memory_tests out_of_memory_test.cpp lab/out_of_memory_test.cpp)
  target_link_libraries(out_of_memory_tests PRIVATE ddg_lab nl_allocation_failure GTest::gtest_main)
  add_test(NAME out_of_memory_tests COMMAND out_of_memory_tests)

  # The lab's model under seeded random actions, sanitized: 100,000 of them in ctest.
  add_executable(lab_soak lab/soak.cpp)
  target_link_libraries(lab_soak PRIVATE ddg_lab)
  add_test(NAME lab_soak COMMAND ${NL_SANITIZE_BUILD_DIR}/bin/lab_soak --actions 100000 --seed 1)

  # Every generated shape, tessellation, resolution 4-128 and seed 1-50: natively only (ten thousand meshes).
  add_executable(shape_catalogue_tests shape_catalogue_test.cpp)
  target_link_libraries(shape_catalogue_tests PRIVATE ddg_core GTest::gtest_main)
  add_test(NAME shape_catalogue COMMAND shape_catalogue_tests)

  add_executable(cli_tests cli_test.cpp)
  target_link_libraries(cli_tests PRIVATE ddg_core GTest::gtest_main)
  target_compile_definitions(cli_tests PRIVATE NL_CLI="$<TARGET_FILE:normals-lab>"
                                               NL_SHARED_MESHES="${NL_SHARED_MESHES}" NL_MESHES="${CMAKE_SOURCE_DIR}/meshes")
  add_test(NAME cli_tests COMMAND cli_tests)

  # The GitHub workflows, which cannot run here: actionlint, and what they run.
  add_test(NAME workflows COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/workflows.mjs ${CMAKE_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/e2e)
  # The web app in headless Chromium (playwright-core from tests/e2e/node_modules, installed by
  # script/setup); screenshots land in build/e2e/ for people to look at.
  # Its features in two entries (each well within a minute and a half): the app's, and the
  # classroom's and the site's, which do not depend on the threads and run only served isolated.
  set(NL_E2E_CLASSROOM classroom,site)
  add_test(NAME web_e2e COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.mjs ${NL_WASM_BUILD_DIR}/site ${CMAKE_SOURCE_DIR}/build/e2e
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/e2e)
  set_tests_properties(web_e2e PROPERTIES ENVIRONMENT E2E_SKIP=${NL_E2E_CLASSROOM})
  add_test(NAME web_e2e_classroom COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.mjs ${NL_WASM_BUILD_DIR}/site ${CMAKE_SOURCE_DIR}/build/e2e
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/e2e)
  set_tests_properties(web_e2e_classroom PROPERTIES ENVIRONMENT E2E_FEATURES=${NL_E2E_CLASSROOM})
  # Again served as a static host without the isolation headers serves it: the one-thread build.
  add_test(NAME web_e2e_plain COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.mjs ${NL_WASM_BUILD_DIR}/site ${CMAKE_SOURCE_DIR}/build/e2e-plain --no-isolation
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/e2e)
endif()
