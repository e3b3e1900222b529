# A project outside cfq that finds the installed package and links cfq::cfq (tests/install/check.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(cfq_consumer LANGUAGES CXX)
find_package(cfq REQUIRED OPTIONAL_COMPONENTS mpi)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cfq::cfq)
# The MPI runner, when the installed cfq has it (tests/install/check.sh asks for it when cfq was built with it).
if(cfq_mpi_FOUND)
  add_executable(consumer_mpi mpi_main.cpp)
  target_link_libraries(consumer_mpi PRIVATE cfq::mpi)
endif()
