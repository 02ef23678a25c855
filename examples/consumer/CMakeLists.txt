# A separate project that uses an installed regrasp: cmake -DCMAKE_PREFIX_PATH=<prefix> ...
cmake_minimum_required(VERSION 3.25)
project(regrasp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(regrasp 0.1 REQUIRED)
add_executable(api_example api_example.cpp)
target_link_libraries(api_example PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments)
