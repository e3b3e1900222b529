# A project outside cfq that finds the installed package and links cfq::cfq (tests/install/check.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(cfq_consumer LANGUAGES CXX)
find_package(cfq REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cfq::cfq)
