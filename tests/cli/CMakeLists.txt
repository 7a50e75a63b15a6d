# End-to-end tests of the binpick executable: exit codes, messages, files.
# bad_inputs_test.cpp: every kind of bad input and its message, the README's
# table "What bad input gets" (BINPICK_UPDATE_README=1 rewrites it).
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
add_executable(cli_tests cli_test.cpp bad_inputs_test.cpp)
target_link_libraries(cli_tests PRIVATE binpick::io binpick::synthetic binpick::objects opencv_imgcodecs ZLIB::ZLIB
                      Threads::Threads GTest::gtest GTest::gtest_main binpick_warnings)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(cli_tests PRIVATE BINPICK_EXE="$<TARGET_FILE:binpick>"
                           BINPICK_DRIVER_EXE="$<TARGET_FILE:binpick-driver>" BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests binpick binpick-driver)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)  # one label: gtest_discover_tests flattens a list

# The main job in its quick form (one repeat of 3 objects per experiment):
# every experiment file loads, runs in the simulated cell and lands in the
# tables. About 30 s on 2 cores.
add_test(NAME reproduce_quick
         COMMAND binpick reproduce --quick --threads 2 --out ${CMAKE_BINARY_DIR}/reproduce-quick)
set_tests_properties(reproduce_quick PROPERTIES LABELS "reproduce" TIMEOUT 1200
                     FIXTURES_SETUP reproduce_results)

# The page reproduce_quick wrote (index.html) in headless Chromium (Debian's,
# installed by tools/install_deps.sh --test): every picture and video loads,
# the tables' numbers are tables.md's; the screenshot stays in
# build/artifacts/results_page.png. About 15 s after reproduce_quick.
add_executable(results_page_tests results_page_test.cpp)
target_link_libraries(results_page_tests PRIVATE opencv_core opencv_imgcodecs GTest::gtest GTest::gtest_main
                      binpick_warnings)
target_compile_definitions(results_page_tests PRIVATE BINPICK_RESULTS_DIR="${CMAKE_BINARY_DIR}/reproduce-quick"
                           BINPICK_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/artifacts")
gtest_discover_tests(results_page_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS browser FIXTURES_REQUIRED reproduce_results TIMEOUT 600)

# binpick-driver run against binpick serve, in two processes (about a minute).
add_executable(virtual_cell_tests virtual_cell_test.cpp)
target_link_libraries(virtual_cell_tests PRIVATE binpick::io GTest::gtest GTest::gtest_main binpick_warnings)
target_compile_definitions(virtual_cell_tests PRIVATE BINPICK_EXE="$<TARGET_FILE:binpick>"
                           BINPICK_DRIVER_EXE="$<TARGET_FILE:binpick-driver>" BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(virtual_cell_tests binpick binpick-driver)
# Run alone: the virtual cell is paced by the wall clock (4x real time), and
# with a sweep's two simulations beside it its RTDE stream fell behind the
# driver's 25-period staleness check before the injected stall did.
gtest_discover_tests(virtual_cell_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 300 RUN_SERIAL TRUE)

# binpick sweep and report: kill -9 and resume, shards, bad folders (about 2 minutes).
add_executable(sweep_cli_tests sweep_test.cpp)
target_link_libraries(sweep_cli_tests PRIVATE GTest::gtest GTest::gtest_main binpick_warnings)
target_compile_definitions(sweep_cli_tests PRIVATE BINPICK_EXE="$<TARGET_FILE:binpick>"
                           BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sweep_cli_tests binpick)
gtest_discover_tests(sweep_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli TIMEOUT 600)

# binpick sweep --slurm --submit on a private single-node Slurm cluster that
# the test starts and stops (tools/slurm_local.sh); skipped where Slurm
# cannot start (not root, packages missing). About 40 s.
add_test(NAME slurm_sweep
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/slurm_sweep_test.sh $<TARGET_FILE:binpick> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep PROPERTIES LABELS "cli;slurm" SKIP_RETURN_CODE 77 TIMEOUT 900)
