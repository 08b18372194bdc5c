# An example consumer of the installed rot package: a project with its own quaternion type
# (toy_quaternion.hpp) gated by rot's property suite. This is all a user needs:
cmake_minimum_required(VERSION 3.25)
project(toy_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rot 0.1 REQUIRED COMPONENTS check)
find_package(GTest REQUIRED)

add_executable(toy_gate toy_gate_test.cpp)
target_link_libraries(toy_gate PRIVATE rot::check GTest::gtest_main)
