## ifem: Immersed Finite Element Method on deal.II
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4.0 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT DEAL_II_WITH_TRILINOS OR NOT DEAL_II_WITH_P4EST OR NOT DEAL_II_WITH_MPI)
  message(FATAL_ERROR "ifem needs deal.II with MPI, p4est and Trilinos.")
endif()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

# ccache is worth more than anything else for a deal.II code on 2 cores.
find_program(CCACHE_PROGRAM ccache)
# With precompiled headers ccache needs these sloppiness settings to cache
# at all (otherwise nearly every call is "uncacheable").
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
    "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
    "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}"
    ${CCACHE_PROGRAM})
endif()

deal_ii_initialize_cached_variables()
project(ifem VERSION 0.1.0 LANGUAGES CXX)

option(IFEM_PRECOMPILED_HEADERS "Precompile the deal.II headers" ON)
include(cmake/ifem_macros.cmake)

# One object library per component (design.md, section 2). Tests link only
# the components they need, so one component's build never waits on another.
ifem_add_component(base)
ifem_add_component(fluid base)
ifem_add_component(solid base)
ifem_add_component(coupling base)
ifem_add_component(physics base solid)
ifem_add_component(solid_problem base solid physics)
ifem_add_component(fsi base fluid solid coupling physics)
ifem_add_component(scenes base fluid solid coupling physics fsi)

# The library `ifem` is the union of the components.
add_library(ifem SHARED)
foreach(_c ${IFEM_COMPONENTS})
  target_sources(ifem PRIVATE $<TARGET_OBJECTS:ifem_${_c}>)
endforeach()
target_include_directories(ifem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
deal_ii_setup_target(ifem)
set_target_properties(ifem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The scene `build/ifem` runs without an argument, embedded at configure time.
set(IFEM_DEFAULT_SCENE prm/disc_in_cavity.prm CACHE STRING "The default scene")
get_filename_component(IFEM_DEFAULT_SCENE_NAME ${IFEM_DEFAULT_SCENE} NAME)
file(READ ${CMAKE_SOURCE_DIR}/${IFEM_DEFAULT_SCENE} IFEM_DEFAULT_SCENE_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IFEM_DEFAULT_SCENE})
configure_file(cmake/default_scene.h.in ${CMAKE_BINARY_DIR}/include/ifem/default_scene.h @ONLY)

add_executable(ifem_exe source/main.cc)
target_include_directories(ifem_exe PRIVATE ${CMAKE_BINARY_DIR}/include)
set_target_properties(ifem_exe PROPERTIES OUTPUT_NAME ifem
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(ifem_exe ifem)
deal_ii_setup_target(ifem_exe)
ifem_use_pch(ifem_exe)

enable_testing()
add_subdirectory(tests)

# `cmake --install build --prefix P` installs the headers, the library, the
# executable and P/lib/cmake/ifem/ifemConfig.cmake, so that a program finds
# it with find_package(ifem) and links ifem::ifem.
include(CMakePackageConfigHelpers)
install(TARGETS ifem EXPORT ifemTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib
  INCLUDES DESTINATION include)
set_target_properties(ifem_exe PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS ifem_exe RUNTIME DESTINATION bin)
install(DIRECTORY include/ifem DESTINATION include)
install(EXPORT ifemTargets NAMESPACE ifem:: DESTINATION lib/cmake/ifem)
configure_package_config_file(cmake/ifemConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ifemConfig.cmake INSTALL_DESTINATION lib/cmake/ifem)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ifemConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ifemConfig.cmake
  ${CMAKE_BINARY_DIR}/ifemConfigVersion.cmake DESTINATION lib/cmake/ifem)
