# A downstream project: find_package(skinwbc) and link skinwbc::host.
cmake_minimum_required(VERSION 3.25)
project(skinwbc_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(skinwbc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skinwbc::host)
