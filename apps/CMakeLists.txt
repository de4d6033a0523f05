add_executable(mpcb mpcb.cpp compose_command.cpp)
target_link_libraries(mpcb PRIVATE mpcb_builder CLI11::CLI11)
