# binpick::objects — the object library: triangle meshes (OBJ, mass properties,
# convex hulls), the object catalogue (models/objects/catalog.yaml, MJCF), and
# importing a user's mesh (assimp reads it, HACD decomposes it).
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
# The imported mesh's SHA-256 (its provenance in the catalogue): OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# HACD comes with Debian's libbullet-extras-dev, without a CMake package.
find_path(HACD_INCLUDE_DIR hacdHACD.h PATH_SUFFIXES bullet/HACD REQUIRED)
find_library(HACD_LIBRARY NAMES HACD REQUIRED)

add_library(binpick_objects
  mesh.cpp
  catalog.cpp
  import.cpp
  ply_header.cpp
  glb_header.cpp)
add_library(binpick::objects ALIAS binpick_objects)
set_target_properties(binpick_objects PROPERTIES OUTPUT_NAME binpick_objects EXPORT_NAME objects)
target_include_directories(binpick_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(binpick_objects SYSTEM PRIVATE ${HACD_INCLUDE_DIR})
target_link_libraries(binpick_objects
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp ${HACD_LIBRARY} OpenSSL::Crypto binpick_warnings)
