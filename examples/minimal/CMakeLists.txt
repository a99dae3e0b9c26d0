# A separate project that uses the installed package:
#   cmake --install <unilight build> --prefix P
#   cmake -S examples/minimal -B build-minimal -DCMAKE_PREFIX_PATH=P && cmake --build build-minimal
cmake_minimum_required(VERSION 3.25)
project(unilight_minimal LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(unilight 0.3 CONFIG REQUIRED)
add_executable(minimal main.cpp)
target_link_libraries(minimal PRIVATE unilight::unilight)
