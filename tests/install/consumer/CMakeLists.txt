# A project outside sidestep that uses its installed libraries (tests/install/run_consumer.cmake).
cmake_minimum_required(VERSION 3.25)
project(sidestep_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sidestep 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sidestep::tracker sidestep::planner sidestep::sim)
