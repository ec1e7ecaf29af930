# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
project(twinmcs_consumer LANGUAGES CXX)
find_package(twinmcs REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE twinmcs::twinmcs)
