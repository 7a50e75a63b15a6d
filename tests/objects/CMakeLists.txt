find_package(mujoco 2.2 REQUIRED)  # imported targets are directory-scoped

add_executable(objects_tests mesh_test.cpp catalog_test.cpp mujoco_objects_test.cpp ply_header_test.cpp
                             glb_header_test.cpp)
target_link_libraries(objects_tests PRIVATE binpick::objects mujoco::mujoco
                      GTest::gtest GTest::gtest_main binpick_warnings)
target_compile_definitions(objects_tests PRIVATE BINPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(objects_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Importing user meshes (assimp, HACD) and settling them in the simulation.
add_executable(import_tests import_test.cpp)
target_link_libraries(import_tests PRIVATE binpick::objects binpick::sim
                      GTest::gtest GTest::gtest_main binpick_warnings)
target_include_directories(import_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(import_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
