# A downstream project using an installed pliant:
#   cmake -S examples/consumer_cmake -B build-consumer -DCMAKE_PREFIX_PATH=<pliant install prefix>
cmake_minimum_required(VERSION 3.16)
project(pliant_consumer LANGUAGES CXX)
find_package(pliant CONFIG REQUIRED)
add_executable(pliant_consumer main.cc)
target_link_libraries(pliant_consumer PRIVATE pliant::ompl)
