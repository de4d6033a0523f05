add_executable(ocp_bench ocp_bench.cpp)
target_link_libraries(ocp_bench PRIVATE mpcb_ocp benchmark::benchmark)
