# Helpers shared by the top-level CMakeLists.txt and tests/.

set(IFEM_PCH_HEADERS
  <deal.II/base/function.h>
  <deal.II/base/parameter_handler.h>
  <deal.II/base/quadrature_lib.h>
  <deal.II/base/tensor.h>
  <deal.II/distributed/tria.h>
  <deal.II/dofs/dof_handler.h>
  <deal.II/fe/fe_q.h>
  <deal.II/fe/fe_system.h>
  <deal.II/fe/fe_values.h>
  <deal.II/grid/tria.h>
  <deal.II/lac/affine_constraints.h>
  <deal.II/lac/trilinos_sparse_matrix.h>
  <deal.II/lac/trilinos_vector.h>
  <deal.II/lac/vector.h>
  <deal.II/numerics/vector_tools.h>)

# All targets share one precompiled header (built with ifem_base), so the
# deal.II headers are parsed once per build, not once per target.
macro(ifem_use_pch _target)
  if(IFEM_PRECOMPILED_HEADERS)
    if("${_target}" STREQUAL "ifem_base")
      target_precompile_headers(${_target} PRIVATE ${IFEM_PCH_HEADERS})
    else()
      target_precompile_headers(${_target} REUSE_FROM ifem_base)
    endif()
  endif()
endmacro()

set(IFEM_COMPONENTS)
# ifem_add_component(NAME [DEPENDS...]): an object library of source/NAME/*.cc
macro(ifem_add_component _name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/${_name}/*.cc)
  if(NOT _src)
    set(_src ${CMAKE_SOURCE_DIR}/cmake/empty.cc)
  endif()
  add_library(ifem_${_name} OBJECT ${_src})
  set_target_properties(ifem_${_name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(ifem_${_name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  deal_ii_setup_target(ifem_${_name})
  ifem_use_pch(ifem_${_name})
  set(IFEM_DEPENDS_${_name} ${ARGN})
  list(APPEND IFEM_COMPONENTS ${_name})
endmacro()

# The object files of a component and of everything it depends on.
function(ifem_component_objects _out)
  set(_all)
  foreach(_c ${ARGN})
    list(APPEND _all ${_c})
    foreach(_d ${IFEM_DEPENDS_${_c}})
      list(APPEND _all ${_d})
      foreach(_dd ${IFEM_DEPENDS_${_d}})
        list(APPEND _all ${_dd})
      endforeach()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES _all)
  set(_objs)
  foreach(_c ${_all})
    list(APPEND _objs $<TARGET_OBJECTS:ifem_${_c}>)
  endforeach()
  set(${_out} ${_objs} PARENT_SCOPE)
endfunction()
