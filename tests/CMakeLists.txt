## ifem tests. Each test is a program (or a .prm run by build/ifem) that
## asserts its own results against independent expectations and exits
## non-zero on failure; where a stored NAME.output exists next to it, the
## printed output (or RESULT file) is also compared by numdiff.
##
## ifem_add_test(NAME n SOURCE s.cc COMPONENTS c... [MPI np] [LABELS l...]
##               [ARGS a...] [NUMDIFF_REL r] [NUMDIFF_ABS a] [TIMEOUT t]
##               [PROGRAM p])
## PROGRAM names the executable (test_p) when several tests run the same
## program with different arguments (default: test_n).
## ifem_add_prm_test(NAME n PRM p.prm [MPI np] [LABELS l...] [ARGS a...]
##               [RESULT file] [EXPECTED file] [NUMDIFF_REL r] [NUMDIFF_ABS a]
##               [EXPECT_FAILURE regex] [TIMEOUT t])
## A .prm test's program runs in its own folder under build/tests/, so the
## .prm's relative `Output directory` lands there.
find_program(NUMDIFF_EXECUTABLE numdiff REQUIRED)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
set(IFEM_MPIEXEC ${MPIEXEC_EXECUTABLE} --oversubscribe --bind-to none)

# A ';' inside one argument (--set "Mesh/Local refinement boxes=a ; b")
# becomes two list elements on the way through ARGN and shifts every
# argument after it, silently: refuse it. ARGV<i> still holds the argument
# as written.
macro(_ifem_reject_semicolons _function _argc)
  math(EXPR _last "${_argc} - 1")
  foreach(_i RANGE ${_last})
    if("${ARGV${_i}}" MATCHES ";")
      message(FATAL_ERROR "${_function}: the argument '${ARGV${_i}}' "
        "contains ';', which CMake would split into two arguments; put "
        "such settings into a .prm file of the test instead")
    endif()
  endforeach()
endmacro()

function(_ifem_register_test _name _dir _expected)
  cmake_parse_arguments(T "" "MPI;NUMDIFF_REL;NUMDIFF_ABS;TIMEOUT;RESULT;EXPECT_FAILURE" "LABELS;COMMAND" ${ARGN})
  set(_cmd ${T_COMMAND})
  if(T_MPI)
    set(_cmd ${IFEM_MPIEXEC} -np ${T_MPI} ${_cmd})
  endif()
  string(REPLACE ";" "\\;" _cmd_escaped "${_cmd}")
  add_test(NAME ${_name}
    COMMAND ${CMAKE_COMMAND}
      "-DTEST_COMMAND=${_cmd_escaped}"
      -DTEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/${_name}
      -DEXPECTED=${_expected}
      -DRESULT_FILE=${T_RESULT}
      -DNUMDIFF=${NUMDIFF_EXECUTABLE}
      -DNUMDIFF_REL=${T_NUMDIFF_REL}
      -DNUMDIFF_ABS=${T_NUMDIFF_ABS}
      "-DEXPECT_FAILURE=${T_EXPECT_FAILURE}"
      -P ${CMAKE_SOURCE_DIR}/cmake/run_test.cmake)
  set_tests_properties(${_name} PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;DEAL_II_NUM_THREADS=1"
    PROCESSORS 1)
  if(T_MPI)
    set_tests_properties(${_name} PROPERTIES PROCESSORS ${T_MPI})
  endif()
  if(T_LABELS)
    set_tests_properties(${_name} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_TIMEOUT)
    set_tests_properties(${_name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  else()
    set_tests_properties(${_name} PROPERTIES TIMEOUT 600)
  endif()
endfunction()

function(ifem_add_test)
  _ifem_reject_semicolons(ifem_add_test ${ARGC})
  cmake_parse_arguments(T "" "NAME;SOURCE;MPI;NUMDIFF_REL;NUMDIFF_ABS;TIMEOUT;PROGRAM" "COMPONENTS;LABELS;ARGS" ${ARGN})
  get_filename_component(_src ${T_SOURCE} ABSOLUTE)
  get_filename_component(_srcdir ${_src} DIRECTORY)
  set(_exe test_${T_NAME})
  if(T_PROGRAM)
    set(_exe test_${T_PROGRAM})
  endif()
  if(NOT TARGET ${_exe})
    ifem_component_objects(_objs ${T_COMPONENTS})
    add_executable(${_exe} ${_src} ${_objs})
    target_include_directories(${_exe} PRIVATE ${CMAKE_SOURCE_DIR}/include)
    deal_ii_setup_target(${_exe})
    ifem_use_pch(${_exe})
    set_target_properties(${_exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin)
  endif()
  set(_expected)
  get_filename_component(_base ${_src} NAME_WE)
  set(_name ${T_NAME})
  if(T_MPI)
    set(_name ${T_NAME}.mpirun${T_MPI})
  endif()
  if(EXISTS ${_srcdir}/${_name}.output)
    set(_expected ${_srcdir}/${_name}.output)
  elseif(EXISTS ${_srcdir}/${T_NAME}.output)
    set(_expected ${_srcdir}/${T_NAME}.output)
  endif()
  _ifem_register_test(${_name} ${CMAKE_CURRENT_BINARY_DIR}/${_name} "${_expected}"
    COMMAND $<TARGET_FILE:${_exe}> ${T_ARGS}
    MPI "${T_MPI}" LABELS ${T_LABELS} NUMDIFF_REL "${T_NUMDIFF_REL}"
    NUMDIFF_ABS "${T_NUMDIFF_ABS}" TIMEOUT "${T_TIMEOUT}")
endfunction()

function(ifem_add_prm_test)
  _ifem_reject_semicolons(ifem_add_prm_test ${ARGC})
  cmake_parse_arguments(T "" "NAME;PRM;MPI;NUMDIFF_REL;NUMDIFF_ABS;TIMEOUT;RESULT;EXPECTED;EXPECT_FAILURE" "LABELS;ARGS" ${ARGN})
  get_filename_component(_prm ${T_PRM} ABSOLUTE)
  set(_expected)
  if(T_EXPECTED)
    get_filename_component(_expected ${T_EXPECTED} ABSOLUTE)
  endif()
  _ifem_register_test(${T_NAME} ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME} "${_expected}"
    COMMAND $<TARGET_FILE:ifem_exe> ${_prm} ${T_ARGS}
    MPI "${T_MPI}" LABELS ${T_LABELS} NUMDIFF_REL "${T_NUMDIFF_REL}"
    NUMDIFF_ABS "${T_NUMDIFF_ABS}" TIMEOUT "${T_TIMEOUT}" RESULT "${T_RESULT}"
    EXPECT_FAILURE "${T_EXPECT_FAILURE}")
endfunction()

# Each component keeps its tests in its own folder and list file.
foreach(_c base fluid solid coupling fsi scenes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_c}/CMakeLists.txt)
    add_subdirectory(${_c})
  endif()
endforeach()
add_subdirectory(physics)

# The installed library: `cmake --install`, then the tutorial program of
# doc/tutorial/step-1 configured with find_package(ifem), built and run.
find_program(IFEM_CCACHE ccache)
add_test(NAME tutorial_step_1
  COMMAND ${CMAKE_COMMAND}
    -DIFEM_BINARY_DIR=${CMAKE_BINARY_DIR}
    -DINSTALL_DIR=${CMAKE_CURRENT_BINARY_DIR}/tutorial_step_1/install
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tutorial_step_1/build
    -DTUTORIAL_DIR=${CMAKE_SOURCE_DIR}/doc/tutorial/step-1
    -DPROGRAM=step-1
    -DCCACHE=${IFEM_CCACHE}
    -P ${CMAKE_SOURCE_DIR}/cmake/tutorial_test.cmake)
set_tests_properties(tutorial_step_1 PROPERTIES TIMEOUT 900
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
