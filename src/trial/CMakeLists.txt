# binpick::trial — one pick attempt over small interfaces (depth source, arm,
# gripper, referee), run records, metrics and reports. No simulator here: the
# simulated cell (binpick::sim) and the real-cell driver implement the
# interfaces.
add_library(binpick_trial record.cpp record_json.cpp report.cpp markdown_table.cpp progress.cpp attempt.cpp run.cpp method.cpp)
add_library(binpick::trial ALIAS binpick_trial)
# OpenSSL's libcrypto: the SHA-256 that names a configuration (configuration_id).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(binpick_trial PUBLIC binpick::core nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto binpick_warnings)
target_include_directories(binpick_trial PRIVATE ${PROJECT_SOURCE_DIR}/src)  # core/rng.hpp, core/validate.hpp
