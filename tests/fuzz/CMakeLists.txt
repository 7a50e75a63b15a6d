# libFuzzer targets (BINPICK_FUZZ=ON, clang only): every parser of outside
# bytes, built with AddressSanitizer and UndefinedBehaviorSanitizer. The
# libraries they link are instrumented for coverage by the top-level
# CMakeLists (-fsanitize=fuzzer-no-link). tools/fuzz.sh runs them.
find_package(Threads REQUIRED)
set(BINPICK_FUZZ_DRIVER fuzz_rtde fuzz_urscript fuzz_depth_stream fuzz_cell_file fuzz_replies)
set(BINPICK_FUZZ_IO fuzz_depth_file fuzz_camera_yaml fuzz_plan_config)
set(BINPICK_FUZZ_SERVERS fuzz_rtde_server fuzz_line_servers)
set(BINPICK_FUZZ_EXPERIMENTS fuzz_experiment fuzz_sweep_files)
set(BINPICK_FUZZ_OBJECTS fuzz_mesh_import fuzz_catalog)
set(BINPICK_FUZZ_ROBOT fuzz_urdf)
foreach(group DRIVER SERVERS IO EXPERIMENTS OBJECTS ROBOT)
  string(TOLOWER ${group} library)
  foreach(name ${BINPICK_FUZZ_${group}})
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE binpick::${library} Threads::Threads binpick_warnings)
    list(APPEND BINPICK_FUZZ_TARGETS ${name})
  endforeach()
endforeach()
add_custom_target(fuzz_all DEPENDS ${BINPICK_FUZZ_TARGETS})
