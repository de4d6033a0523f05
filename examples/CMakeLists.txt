# Examples, built with everything else so they cannot rot; each runs as a test.
add_executable(custom_primitive custom_primitive.cpp)
target_link_libraries(custom_primitive PRIVATE mpcb_primitives)
add_test(NAME example.custom_primitive COMMAND custom_primitive)
add_test(NAME example.custom_primitive_with_config
         COMMAND custom_primitive ${PROJECT_SOURCE_DIR}/config/default.yaml)
