add_executable(mpcb mpcb.cpp)
target_link_libraries(mpcb PRIVATE mpcb_ocp CLI11::CLI11)
