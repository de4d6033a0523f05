# Strict reading of the YAML configuration (config/default.yaml): the layer below all others,
# depending on yaml-cpp only. Each part describes its own sections (config_io::Fields).
add_library(mpcb_config_io strict_yaml.cpp text_file.cpp)
target_include_directories(mpcb_config_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mpcb_config_io PUBLIC yaml-cpp)

add_executable(config_io_tests test/strict_yaml_test.cpp)
target_link_libraries(config_io_tests PRIVATE mpcb_config_io GTest::gtest_main)
gtest_discover_tests(config_io_tests)
