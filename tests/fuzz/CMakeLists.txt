# libFuzzer targets (BINPICK_FUZZ=ON, clang only): every parser of outside
# bytes, built with AddressSanitizer and UndefinedBehaviorSanitizer. The
# libraries they link are instrumented for coverage by the top-level
# CMakeLists (-fsanitize=fuzzer-no-link). tools/fuzz.sh runs them.
set(BINPICK_FUZZ_DRIVER fuzz_rtde fuzz_urscript fuzz_depth_stream fuzz_cell_file)
set(BINPICK_FUZZ_IO fuzz_depth_file fuzz_camera_yaml fuzz_plan_config)
set(BINPICK_FUZZ_OBJECTS fuzz_mesh_import)
foreach(name ${BINPICK_FUZZ_DRIVER} ${BINPICK_FUZZ_IO} ${BINPICK_FUZZ_OBJECTS})
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE binpick_warnings)
endforeach()
foreach(name ${BINPICK_FUZZ_DRIVER})
  target_link_libraries(${name} PRIVATE binpick::driver)
endforeach()
foreach(name ${BINPICK_FUZZ_IO})
  target_link_libraries(${name} PRIVATE binpick::io)
endforeach()
target_link_libraries(fuzz_mesh_import PRIVATE binpick::objects)
add_custom_target(fuzz_all DEPENDS ${BINPICK_FUZZ_DRIVER} ${BINPICK_FUZZ_IO} ${BINPICK_FUZZ_OBJECTS})
