# libFuzzer targets (BINPICK_FUZZ=ON, clang only): every parser of outside
# bytes, built with AddressSanitizer and UndefinedBehaviorSanitizer. The
# libraries they link are instrumented for coverage by the top-level
# CMakeLists (-fsanitize=fuzzer-no-link). tools/fuzz.sh runs them.
set(BINPICK_FUZZ_TARGETS fuzz_rtde fuzz_urscript fuzz_depth_stream fuzz_cell_file)
foreach(name ${BINPICK_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE binpick::driver binpick_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS ${BINPICK_FUZZ_TARGETS})
