find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(cfq_tests
  main.cpp
)
target_link_libraries(cfq_tests PRIVATE cfq::cfq Catch2::Catch2)
target_compile_definitions(cfq_tests PRIVATE CFQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFQ_BINARY_DIR="${PROJECT_BINARY_DIR}")
catch_discover_tests(cfq_tests)
