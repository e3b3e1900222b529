add_executable(cfq_bench bench_main.cpp)
set_target_properties(cfq_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cfq_bench PRIVATE cfq::cfq benchmark::benchmark)
target_compile_definitions(cfq_bench PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
