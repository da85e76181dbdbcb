# A project outside the tree that uses the installed library: find_package(pedgait).
cmake_minimum_required(VERSION 3.25)
project(pedgait_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(pedgait REQUIRED)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/01_control_loop.cpp)
target_link_libraries(consumer PRIVATE pedgait::pedgait)
