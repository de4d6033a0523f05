add_executable(mpcb mpcb.cpp report_command.cpp)
target_link_libraries(mpcb PRIVATE mpcb_ocp mpcb_report CLI11::CLI11)
