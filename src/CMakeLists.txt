# binpick::core — the grasp core. Depends on Eigen and OpenCV only: no file
# I/O, no clocks, no globals.
add_library(binpick_core
  core/camera.cpp
  core/depth_image.cpp
  core/roi.cpp
  core/task_space.cpp
  core/gripper.cpp
  core/sampling.cpp
  core/background.cpp
  core/filtering.cpp
  core/clustering.cpp
  core/axis.cpp
  core/gdi.cpp
  core/gdi_plus.cpp
  core/grasp.cpp
  core/baselines.cpp
  core/planner.cpp
  core/visualize.cpp)
add_library(binpick::core ALIAS binpick_core)
set_target_properties(binpick_core PROPERTIES OUTPUT_NAME binpick_core EXPORT_NAME core)
target_include_directories(binpick_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(binpick_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE $<BUILD_INTERFACE:binpick_warnings>)
if(BINPICK_SANITIZE)
  # A sanitized build's library needs its sanitizers' run-time in whatever links it.
  target_link_options(binpick_core INTERFACE -fsanitize=${BINPICK_SANITIZE})
endif()

# binpick::synthetic — ray-cast scenes of primitives (built-in scenes, tests).
add_library(binpick_synthetic sim/synthetic_scene.cpp sim/kinect_noise.cpp)
add_library(binpick::synthetic ALIAS binpick_synthetic)
target_link_libraries(binpick_synthetic PUBLIC binpick::core PRIVATE binpick_warnings)

# binpick::robot — the UR5 from models/ur5/ur5.urdf: kinematics, closed-form IK.
add_subdirectory(robot)
add_subdirectory(objects)

# binpick::trial — the pick attempt and the clear-the-bin run over small
# interfaces, run records, metrics, reports (uses nlohmann_json,
# found here for it and for binpick::io below).
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(trial)

# binpick::sim — the MuJoCo cell and its off-screen renderer (OSMesa).
find_package(mujoco 2.2 REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)  # libOSMesa itself is opened at run time
add_library(binpick_sim sim/cell.cpp sim/renderer_osmesa.cpp sim/arm.cpp sim/scene_builder.cpp sim/settle.cpp
  sim/trial_cell.cpp sim/scene_generation.cpp sim/sleep.cpp sim/box_prefilter.cpp sim/oracle.cpp sim/true_segmentation.cpp)
add_library(binpick::sim ALIAS binpick_sim)
target_include_directories(binpick_sim PRIVATE ${OSMESA_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(binpick_sim PRIVATE BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(binpick_sim PUBLIC binpick::core binpick::robot binpick::objects binpick::trial binpick::synthetic mujoco::mujoco
                      PRIVATE ${CMAKE_DL_LIBS} opencv_imgproc binpick_warnings)

# binpick::io — the edges: depth, camera and config files, results.
find_package(yaml-cpp REQUIRED)
# PNG and TIFF through libpng and libtiff themselves: OpenCV's imgcodecs
# brings about a hundred libraries (GDAL's) that every process then loads.
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
# Markdown to HTML (the results page) through cmark-gfm and its table extension.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
find_library(CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)
add_library(binpick_io
  io/depth_io.cpp
  io/camera_io.cpp
  io/config_io.cpp
  io/results_io.cpp
  io/image_codec.cpp
  io/html.cpp)
add_library(binpick::io ALIAS binpick_io)
target_include_directories(binpick_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(binpick_io
  PUBLIC binpick::core nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp PNG::PNG TIFF::TIFF PkgConfig::CMARK_GFM ${CMARK_GFM_EXTENSIONS} binpick_warnings)

find_package(PkgConfig REQUIRED)
# binpick::plot — bar charts (PNG and SVG) through PLplot, in-process
# (Debian's libplplot-dev; its cairo and SVG drivers). Depends on nothing of
# binpick's; binpick::experiments gives it the results' numbers.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(binpick_plot plot/chart.cpp)
add_library(binpick::plot ALIAS binpick_plot)
target_include_directories(binpick_plot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(binpick_plot PUBLIC opencv_core PRIVATE PkgConfig::PLPLOT opencv_imgproc binpick_warnings)
# binpick::experiments — experiment files and the runner that plays them in
# the simulated cell on every core (binpick::trial's loop over binpick::sim),
# and the tables and plots of their results.
add_library(binpick_experiments bench/experiment.cpp bench/sweep.cpp bench/charts.cpp bench/results_page.cpp bench/grade.cpp)
add_library(binpick::experiments ALIAS binpick_experiments)
target_include_directories(binpick_experiments PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(binpick_experiments PUBLIC binpick::trial binpick::sim binpick::io binpick::plot
                      PRIVATE yaml-cpp opencv_core binpick_warnings)

# binpick::driver — the real cell's adapters: the UR controller's RTDE,
# dashboard and secondary (URScript) interfaces and the Robotiq gripper's
# URCap socket, over blocking TCP with deadlines (POSIX sockets).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FREENECT REQUIRED IMPORTED_TARGET libfreenect)  # Debian's libfreenect-dev
add_library(binpick_driver driver/tcp.cpp driver/rtde.cpp driver/rtde_variables.cpp driver/dashboard.cpp driver/urscript.cpp driver/robotiq.cpp
  driver/gripper.cpp driver/arm.cpp driver/kinect.cpp driver/ur_modes.cpp driver/real_cell.cpp
  driver/depth_stream.cpp driver/cell_file.cpp)
add_library(binpick::driver ALIAS binpick_driver)
# The cell file reader shares binpick::io's strict YAML scalars (src/io/yaml_scalars.hpp, header only).
target_include_directories(binpick_driver PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(binpick_driver PUBLIC binpick::trial binpick::robot Threads::Threads
                      PRIVATE PkgConfig::FREENECT freenect_sync yaml-cpp binpick_warnings)

# binpick::servers — the virtual cell's protocol servers (RTDE, secondary
# interface, dashboard, URCap socket, depth frames) in front of small backend
# interfaces; binpick::virtual_cell puts the simulated cell behind them.
add_subdirectory(serve)

# The binpick command line.
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
# binpick: `plan` and `scene` with the grasp core and the readers alone (a
# frame in well under 50 ms); the other subcommands are binpick-full's,
# which binpick runs for them (cli/app.hpp).
add_library(binpick_cli_plan OBJECT cli/app.cpp cli/plan_command.cpp)
add_dependencies(binpick_cli_plan binpick_version_header)
target_include_directories(binpick_cli_plan PRIVATE ${BINPICK_GENERATED_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(binpick_cli_plan PRIVATE binpick::core binpick::io binpick::synthetic CLI11::CLI11 spdlog::spdlog
                      binpick_warnings)
add_executable(binpick cli/front_main.cpp)
add_dependencies(binpick binpick_full)
target_include_directories(binpick PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(binpick PRIVATE BINPICK_LIBEXEC_DIR="${CMAKE_INSTALL_FULL_LIBEXECDIR}/binpick")
target_link_libraries(binpick PRIVATE binpick_cli_plan binpick::core binpick::io binpick::synthetic CLI11::CLI11
                      spdlog::spdlog binpick_warnings)
add_executable(binpick_full cli/main.cpp cli/render_command.cpp cli/objects_command.cpp cli/trial_command.cpp
  cli/serve_command.cpp cli/video_file.cpp)
set_target_properties(binpick_full PROPERTIES OUTPUT_NAME binpick-full)
add_dependencies(binpick_full binpick_version_header binpick_video)
target_include_directories(binpick_full PRIVATE ${BINPICK_GENERATED_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(binpick_full PRIVATE BINPICK_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/binpick")
target_link_libraries(binpick_full PRIVATE binpick_cli_plan binpick::core binpick::io binpick::synthetic binpick::sim
                      binpick::objects binpick::experiments binpick::virtual_cell
                      CLI11::CLI11 spdlog::spdlog ${CMAKE_DL_LIBS} binpick_warnings)
# --video's MP4 writer, OpenCV's videoio: a plugin binpick loads only when a
# video is asked for (cli/video_plugin.hpp), beside the executable.
add_library(binpick_video MODULE cli/video_plugin.cpp)
target_include_directories(binpick_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(binpick_video PRIVATE opencv_core opencv_videoio binpick_warnings)
set_target_properties(binpick_video PROPERTIES PREFIX "lib" OUTPUT_NAME binpick_video)

# The real cell's executable: the same grasp core, the driver's adapters.
add_executable(binpick-driver cli/driver_main.cpp cli/driver_run.cpp)
add_dependencies(binpick-driver binpick_version_header)
target_include_directories(binpick-driver PRIVATE ${BINPICK_GENERATED_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
# `check` reads models/ur5/ur5.urdf from here unless --urdf or BINPICK_DATA_DIR says otherwise.
target_compile_definitions(binpick-driver PRIVATE BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# binpick::experiments for the experiment files (it brings the simulation
# along: the experiment's scene part; see README, the virtual cell).
target_link_libraries(binpick-driver PRIVATE binpick::driver binpick::io binpick::experiments CLI11::CLI11 binpick_warnings)
foreach(program binpick binpick_full binpick-driver)
  binpick_sanitized_program(${program})
endforeach()
