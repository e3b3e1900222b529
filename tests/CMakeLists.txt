find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(cfq_tests
  main.cpp
  scenario/bad_corpus_test.cpp
  scenario/loader_test.cpp
  discretisation/constraints_test.cpp
  discretisation/free_space_test.cpp
  discretisation/lattice_test.cpp
  discretisation/macro_states_test.cpp
  world/box2d_world_test.cpp
  world/conformance_test.cpp
  world/grid_world_test.cpp
)
target_include_directories(cfq_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cfq_tests PRIVATE cfq::cfq Catch2::Catch2)
target_compile_definitions(cfq_tests PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
catch_discover_tests(cfq_tests)
