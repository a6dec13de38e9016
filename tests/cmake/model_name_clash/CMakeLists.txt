# Two models of one name through tripodyn_add_model (check_model_name_clash.cmake
# configures this with CASE=same_dir or CASE=two_dirs). The generator is a
# stand-in: nothing is built, only configured and generated.
cmake_minimum_required(VERSION 3.20)
project(model_name_clash LANGUAGES CXX)
add_executable(tripodyn::tripodyn-gen IMPORTED)
set_target_properties(tripodyn::tripodyn-gen PROPERTIES IMPORTED_LOCATION "${CMAKE_COMMAND}")
include(${TRIPODYN_SOURCE_DIR}/cmake/TripodynModel.cmake)

if(CASE STREQUAL "same_dir")
  tripodyn_add_model(first MODEL ${CMAKE_CURRENT_SOURCE_DIR}/a.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen)
  tripodyn_add_model(second MODEL ${CMAKE_CURRENT_SOURCE_DIR}/b.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen)
elseif(CASE STREQUAL "two_dirs")
  tripodyn_add_model(first MODEL ${CMAKE_CURRENT_SOURCE_DIR}/a.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen_a)
  tripodyn_add_model(second MODEL ${CMAKE_CURRENT_SOURCE_DIR}/b.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen_b)
  add_executable(program main.cpp)
  target_link_libraries(program PRIVATE first second)
elseif(CASE STREQUAL "two_dirs_two_programs")  # allowed: each program has one arm
  tripodyn_add_model(first MODEL ${CMAKE_CURRENT_SOURCE_DIR}/a.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen_a)
  tripodyn_add_model(second MODEL ${CMAKE_CURRENT_SOURCE_DIR}/b.yaml NAME arm OUTPUT_DIR ${CMAKE_BINARY_DIR}/gen_b)
  add_executable(program_a main.cpp)
  target_link_libraries(program_a PRIVATE first)
  add_executable(program_b main.cpp)
  target_link_libraries(program_b PRIVATE second)
endif()
