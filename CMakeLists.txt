cmake_minimum_required(VERSION 3.16)
project(binpick VERSION 0.1.0 DESCRIPTION "Physics-simulated bin-picking benchmark" LANGUAGES CXX)

option(BINPICK_BUILD_TESTS "Build the test suite" ON)
option(BINPICK_BUILD_BENCHMARKS "Build the Google Benchmark targets" OFF)
option(BINPICK_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(BINPICK_FUZZ "Build the libFuzzer targets (clang; everything built with ASan + UBSan)" OFF)
set(BINPICK_SANITIZE "" CACHE STRING
    "Build everything with sanitizers: address,undefined or thread (tools/sanitize.sh); empty for none")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# No build type is forced; with single-config generators and none given, the
# compiler's defaults apply. Pass -DCMAKE_BUILD_TYPE=Release for speed.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

if(BINPICK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BINPICK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every translation unit instrumented for coverage and checked by the
  # sanitizers; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BINPICK_SANITIZE)
  if(NOT BINPICK_SANITIZE MATCHES "^(address,undefined|address|undefined|thread)$")
    message(FATAL_ERROR "BINPICK_SANITIZE='${BINPICK_SANITIZE}': one of address,undefined, address, undefined, thread")
  endif()
  if(BINPICK_FUZZ)
    message(FATAL_ERROR "BINPICK_FUZZ already builds with ASan + UBSan: leave BINPICK_SANITIZE empty")
  endif()
  # Every translation unit, tests and executables included; a sanitizer report
  # ends the process (undefined behaviour too), so a test that meets one fails.
  add_compile_options(-fsanitize=${BINPICK_SANITIZE} -fno-omit-frame-pointer)
  if(BINPICK_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${BINPICK_SANITIZE})
endif()
# binpick_sanitized_program(TARGET): in a sanitized build, the program runs
# OpenCV's parallel_for_ on the calling thread, not on oneTBB's workers
# (tests/sanitize/opencv_serial.cpp says why); nothing otherwise.
function(binpick_sanitized_program target)
  if(BINPICK_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitize/opencv_serial.cpp)
    target_link_libraries(${target} PRIVATE opencv_core)
  endif()
endfunction()

# Warnings for every binpick target, errors only when asked.
add_library(binpick_warnings INTERFACE)
target_compile_options(binpick_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
if(BINPICK_WERROR)
  target_compile_options(binpick_warnings INTERFACE -Werror)
endif()

# The version and git commit are baked into a generated header at every build.
set(BINPICK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(binpick_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${BINPICK_GENERATED_DIR}/binpick/version.hpp
          -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${BINPICK_GENERATED_DIR}/binpick/version.hpp
  COMMENT "Writing binpick/version.hpp")

add_subdirectory(src)
add_subdirectory(tools)

if(BINPICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(BINPICK_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

if(BINPICK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# install(EXPORT): find_package(binpick) then link binpick::core.
install(DIRECTORY include/binpick/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/binpick)
install(TARGETS binpick_core EXPORT binpickTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS binpick binpick-driver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS binpick_full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/binpick)
install(TARGETS binpick_video LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/binpick)
install(EXPORT binpickTargets NAMESPACE binpick:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binpick)
configure_package_config_file(cmake/binpickConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/binpickConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binpick)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/binpickConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/binpickConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/binpickConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/binpick)
