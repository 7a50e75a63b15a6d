find_package(GTest REQUIRED)
include(GoogleTest)

# binpick_add_test(NAME SOURCES... LIBS ...): one test executable, its cases
# registered with ctest one by one.
function(binpick_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main binpick_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  binpick_sanitized_program(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

binpick_add_test(core_tests
  SOURCES core/camera_test.cpp core/roi_test.cpp core/sampling_test.cpp
          core/background_test.cpp core/filtering_test.cpp core/clustering_test.cpp
          core/axis_test.cpp core/gdi_test.cpp core/gdi_plus_test.cpp core/planner_test.cpp
          core/baselines_test.cpp core/visualize_test.cpp core/task_space_test.cpp
  LIBS binpick::core binpick::synthetic)

binpick_add_test(synthetic_tests
  SOURCES sim/synthetic_scene_test.cpp sim/kinect_noise_test.cpp
  LIBS binpick::synthetic)

binpick_add_test(io_tests
  SOURCES io/depth_io_test.cpp io/camera_io_test.cpp io/config_io_test.cpp
          io/results_io_test.cpp
  LIBS binpick::io binpick::synthetic opencv_imgcodecs)

binpick_add_test(sim_tests
  SOURCES sim/renderer_test.cpp sim/cell_test.cpp sim/arm_test.cpp sim/settle_test.cpp sim/trial_test.cpp sim/release_test.cpp
          sim/sleep_test.cpp sim/oracle_test.cpp sim/box_prefilter_test.cpp
  LIBS binpick::sim binpick::experiments binpick::driver opencv_imgproc)

# 20 settled bin scenes seen by the tilted camera, planned three ways.
binpick_add_test(tilted_tote_tests
  SOURCES sim/tilted_tote_test.cpp sim/gdi_plus_frames_test.cpp
  LIBS binpick::sim)

binpick_add_test(bench_tests
  SOURCES bench/sweep_test.cpp bench/charts_test.cpp bench/grade_test.cpp
  LIBS binpick::experiments)

binpick_add_test(plot_tests
  SOURCES plot/chart_test.cpp
  LIBS binpick::plot opencv_core)

add_subdirectory(cli)
add_subdirectory(robot)
add_subdirectory(objects)
add_subdirectory(trial)
add_subdirectory(consumer)

binpick_add_test(driver_tests
  SOURCES driver/tcp_test.cpp
          driver/rtde_test.cpp driver/rtde_variables_test.cpp driver/fake_rtde.cpp
          driver/dashboard_test.cpp driver/urscript_test.cpp driver/robotiq_test.cpp driver/fake_ur.cpp
          driver/driver_cli_test.cpp driver/gripper_test.cpp driver/kinect_test.cpp driver/arm_test.cpp driver/fake_controller.cpp
          driver/depth_stream_test.cpp
          driver/cell_file_test.cpp
          driver/real_cell_test.cpp
  LIBS binpick::driver binpick::servers binpick::synthetic)
target_compile_definitions(driver_tests PRIVATE BINPICK_DRIVER_EXE="$<TARGET_FILE:binpick-driver>"
  BINPICK_UR5_URDF="${PROJECT_SOURCE_DIR}/models/ur5/ur5.urdf"
  BINPICK_EXAMPLE_CELL="${PROJECT_SOURCE_DIR}/scenes/cells/example_ur5_cell.yaml"
  BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(driver_tests binpick-driver)

# The virtual cell's protocol servers against the driver's real clients.
binpick_add_test(servers_tests
  SOURCES serve/line_server_test.cpp
          serve/robotiq_server_test.cpp
          serve/dashboard_server_test.cpp
          serve/depth_server_test.cpp
          serve/rtde_server_test.cpp
  LIBS binpick::servers)

# The virtual cell in-process: the simulation behind the servers.
binpick_add_test(virtual_cell_physics_tests
  SOURCES serve/virtual_cell_test.cpp
  LIBS binpick::virtual_cell)
target_compile_definitions(virtual_cell_physics_tests PRIVATE BINPICK_UR5_URDF="${PROJECT_SOURCE_DIR}/models/ur5/ur5.urdf")
