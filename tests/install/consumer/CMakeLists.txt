# A project outside odeval, built against an installed odeval by the
# install.find_package test: find_package and the imported target only.
cmake_minimum_required(VERSION 3.25)
project(odeval_consumer LANGUAGES CXX)

find_package(odeval 0.1 REQUIRED)

add_executable(odeval_consumer main.cpp)
target_link_libraries(odeval_consumer PRIVATE odeval::core)
