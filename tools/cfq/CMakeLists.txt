add_executable(cfq_tool main.cpp check_command.cpp flow_command.cpp simulate_command.cpp)
set_target_properties(cfq_tool PROPERTIES OUTPUT_NAME cfq RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cfq_tool PRIVATE cfq::cfq CLI11::CLI11)
