# The Python module: the extension cfq._cfq (pybind11) beside the pure-Python package python/cfq, assembled in
# BUILD/python/cfq so that `PYTHONPATH=BUILD/python /usr/bin/python3 -c "import cfq"` works from the build tree.
pybind11_add_module(cfq_python src/module.cpp src/bind_scenario.cpp src/bind_worlds.cpp src/bind_experiment.cpp
                    src/python_agent.cpp)
set_target_properties(cfq_python PROPERTIES OUTPUT_NAME _cfq LIBRARY_OUTPUT_DIRECTORY ${CFQ_PYTHON_PACKAGE_DIR})
target_link_libraries(cfq_python PRIVATE cfq::cfq nlohmann_json::nlohmann_json)

file(GLOB cfq_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfq/*.py)
foreach(source ${cfq_python_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CFQ_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()

# Where the registered Gymnasium ids find the shipped scenarios (cfq/registration.py): the source tree for
# the build tree's package, the installed copy for the installed one.
file(WRITE ${CFQ_PYTHON_PACKAGE_DIR}/_paths.py
     "# Written by CMake: where this package finds cfq's shipped scenarios.\nSCENARIOS_DIR = \"${PROJECT_SOURCE_DIR}/scenarios\"\n")
# Installed, relative to the package itself, so that cmake --install --prefix P finds P's copy.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
     "# Written by CMake: where this package finds cfq's shipped scenarios (PREFIX/${CMAKE_INSTALL_DATADIR}/cfq/scenarios).\n"
     "import pathlib\n\n"
     "_prefix = pathlib.Path(__file__).resolve().parent\n"
     "for _ in \"${CFQ_PYTHON_INSTALL_DIR}/cfq\".split(\"/\"):\n"
     "    _prefix = _prefix.parent\n"
     "SCENARIOS_DIR = str(_prefix / \"${CMAKE_INSTALL_DATADIR}\" / \"cfq\" / \"scenarios\")\n")

# Where Debian's python3 finds it: its dist-packages below the install prefix.
install(TARGETS cfq_python LIBRARY DESTINATION ${CFQ_PYTHON_INSTALL_DIR}/cfq)
install(FILES ${cfq_python_sources} ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
        DESTINATION ${CFQ_PYTHON_INSTALL_DIR}/cfq)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/cfq
        PATTERN "floors/ipa" EXCLUDE)
