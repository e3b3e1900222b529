add_executable(cfq_tool main.cpp check_command.cpp compare_command.cpp experiment_options.cpp flow_command.cpp map_command.cpp plots.cpp
                        run_command.cpp simulate_command.cpp)
set_target_properties(cfq_tool PROPERTIES OUTPUT_NAME cfq RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cfq_tool PRIVATE cfq::cfq CLI11::CLI11)
if(TARGET cfq_mpi)
  target_link_libraries(cfq_tool PRIVATE cfq::mpi)
endif()
target_compile_definitions(cfq_tool PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFQ_VERSION="${PROJECT_VERSION}")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cfq)
