add_executable(mpcb mpcb.cpp)
target_link_libraries(mpcb PRIVATE mpcb_builder CLI11::CLI11)
