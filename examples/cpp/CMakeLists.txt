# A program using the installed proctex package, as a user's project would (docs/library.md):
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=P && cmake --build build/example
cmake_minimum_required(VERSION 3.25)
project(proctex_example LANGUAGES CXX)

find_package(proctex 0.1 CONFIG REQUIRED)

add_executable(bake_and_sample bake_and_sample.cpp)
target_link_libraries(bake_and_sample PRIVATE proctex::texture proctex::noise)
