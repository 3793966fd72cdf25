# A planner plugin built out of tree against an installed Junction:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<junction prefix> && cmake --build build
#   junction --plugin build/libone_by_one.so list planners
#   junction --plugin build/libone_by_one.so compare --scenario paper-1 --planners example.one-by-one,PP --out cmp
cmake_minimum_required(VERSION 3.22)
project(junction_one_by_one LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(junction REQUIRED)
add_library(one_by_one MODULE OneByOne.cpp)
target_link_libraries(one_by_one PRIVATE junction::planners)
target_compile_options(one_by_one PRIVATE -Wall -Wextra -Wpedantic)
