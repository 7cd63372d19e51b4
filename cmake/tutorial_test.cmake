# ctest of the installed library: install ifem into INSTALL_DIR, configure
# and build the tutorial in TUTORIAL_DIR against it with find_package(ifem),
# and run it (it checks its own result and exits non-zero on failure).
execute_process(COMMAND ${CMAKE_COMMAND} --install ${IFEM_BINARY_DIR}
    --prefix ${INSTALL_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
set(_launcher)
if(CCACHE)
  set(_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${TUTORIAL_DIR} -B ${WORK_DIR}
    -Difem_DIR=${INSTALL_DIR}/lib/cmake/ifem -DCMAKE_BUILD_TYPE=Release
    ${_launcher} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the tutorial against the install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the tutorial failed")
endif()
execute_process(COMMAND ${WORK_DIR}/${PROGRAM} WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the tutorial failed (exit code ${rc})")
endif()
