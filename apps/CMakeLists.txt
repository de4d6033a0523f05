add_executable(mpcb mpcb.cpp verify_command.cpp bench_command.cpp)
target_link_libraries(mpcb PRIVATE mpcb_ocp mpcb_solver CLI11::CLI11 nlohmann_json::nlohmann_json)
