# The OBJ fuzzer (clang's libFuzzer, with AddressSanitizer and UndefinedBehaviorSanitizer), built by
# the fuzz preset and run for a bounded time by the native ctest (obj_fuzz).
add_executable(obj_fuzzer obj_fuzzer.cpp)
target_link_libraries(obj_fuzzer PRIVATE ddg_core)
target_link_options(obj_fuzzer PRIVATE -fsanitize=fuzzer)
