add_executable(cfq_tool main.cpp check_command.cpp compare_command.cpp experiment_options.cpp flow_command.cpp init_command.cpp map_command.cpp plots.cpp
                        report_command.cpp run_command.cpp simulate_command.cpp)
set_target_properties(cfq_tool PROPERTIES OUTPUT_NAME cfq RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cfq_tool PRIVATE cfq::cfq CLI11::CLI11)
if(TARGET cfq_mpi)
  target_link_libraries(cfq_tool PRIVATE cfq::mpi)
endif()
target_compile_definitions(cfq_tool PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFQ_VERSION="${PROJECT_VERSION}")
# The drawing scripts the program runs, beside it in PREFIX/share/cfq (tools/cfq/plots.cpp finds them there),
# with the picture module they share with the Python package's render().
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/cfq/plot.py ${PROJECT_SOURCE_DIR}/tools/cfq/report.py
                 ${PROJECT_SOURCE_DIR}/tools/cfq/replay.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cfq)
install(FILES ${PROJECT_SOURCE_DIR}/tools/cfq/results.py ${PROJECT_SOURCE_DIR}/python/cfq/picture.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cfq)
