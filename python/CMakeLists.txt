# The Python module: the extension cfq._cfq (pybind11) beside the pure-Python package python/cfq, assembled in
# BUILD/python/cfq so that `PYTHONPATH=BUILD/python /usr/bin/python3 -c "import cfq"` works from the build tree.
pybind11_add_module(cfq_python src/module.cpp)
set_target_properties(cfq_python PROPERTIES OUTPUT_NAME _cfq LIBRARY_OUTPUT_DIRECTORY ${CFQ_PYTHON_PACKAGE_DIR})
target_link_libraries(cfq_python PRIVATE cfq::cfq nlohmann_json::nlohmann_json)

file(GLOB cfq_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfq/*.py)
foreach(source ${cfq_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CFQ_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# Where Debian's python3 finds it: its dist-packages below the install prefix.
install(TARGETS cfq_python LIBRARY DESTINATION ${CFQ_PYTHON_INSTALL_DIR}/cfq)
install(FILES ${cfq_python_sources} DESTINATION ${CFQ_PYTHON_INSTALL_DIR}/cfq)
