# libFuzzer targets (clang only), built in build-sanitize/ with the sanitized
# tests: scripts/configure-sanitized.sh configures it (clang 14,
# -DTRIPODYN_FUZZ=ON), fuzz/smoke.sh and fuzz/long-run.sh build and run them.
# TRIPODYN_FUZZ turns on TRIPODYN_SANITIZE (ASan + UBSan) for everything,
# and libFuzzer's coverage instrumentation for the generator library.
# fuzz/smoke.sh runs each target for a short while (CI); fuzz/long-run.sh
# for as long as you like, then compiles every accepted model's code.
target_compile_options(tripodyn_gen_lib PRIVATE -fsanitize=fuzzer-no-link)
foreach(target parser generate urdf)
  add_executable(tripodyn_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(tripodyn_fuzz_${target} PRIVATE tripodyn_gen_lib)
  target_compile_options(tripodyn_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(tripodyn_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI's option parsing (fuzz_cli_options.cpp): the program's own objects,
# instrumented for coverage, with options_only() set by the target.
target_compile_options(tripodyn_cli_commands PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(tripodyn_cli_core PRIVATE -fsanitize=fuzzer-no-link)
add_executable(tripodyn_fuzz_cli_options fuzz_cli_options.cpp)
target_link_libraries(tripodyn_fuzz_cli_options PRIVATE tripodyn_cli_commands)
target_compile_options(tripodyn_fuzz_cli_options PRIVATE -fsanitize=fuzzer)
target_link_options(tripodyn_fuzz_cli_options PRIVATE -fsanitize=fuzzer)
