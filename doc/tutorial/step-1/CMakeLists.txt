# A program of one's own on the ifem library: configure it with
#   cmake -S . -B build -Difem_DIR=<prefix>/lib/cmake/ifem
cmake_minimum_required(VERSION 3.13.4)
find_package(deal.II 9.4 REQUIRED HINTS ${deal.II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()
project(step-1 LANGUAGES CXX)
find_package(ifem 0.1 REQUIRED)
add_executable(step-1 step-1.cc)
target_link_libraries(step-1 ifem::ifem)
deal_ii_setup_target(step-1)
