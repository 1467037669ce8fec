# ctest driver: install grainshape from BUILD_DIR into WORK_DIR/prefix, build the consumer (asking for
# COMPONENT only), run it. With STATIC_FROM=<source dir>, first configure and build a static library
# build of the modules MODULES from that source into WORK_DIR/static, and install that instead.
file(REMOVE_RECURSE ${WORK_DIR})
if(NOT COMPONENT)
  set(COMPONENT form)
endif()
if(STATIC_FROM)
  string(REPLACE "," ";" MODULES "${MODULES}") # given comma-separated: a ;-list does not survive the command line
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${STATIC_FROM} -B ${WORK_DIR}/static -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF "-DGRAINSHAPE_MODULES=${MODULES}" -DGRAINSHAPE_BUILD_APPS=OFF
    -DGRAINSHAPE_BUILD_VALIDATION=OFF -DBUILD_TESTING=OFF RESULT_VARIABLE r OUTPUT_QUIET)
  if(r)
    message(FATAL_ERROR "static library build: configure failed: ${r}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/static RESULT_VARIABLE r OUTPUT_QUIET)
  if(r)
    message(FATAL_ERROR "static library build failed: ${r}")
  endif()
  set(BUILD_DIR ${WORK_DIR}/static)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE r OUTPUT_QUIET)
if(r)
  message(FATAL_ERROR "install failed: ${r}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release -DCONSUMER_COMPONENT=${COMPONENT} RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer configure failed: ${r}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer build failed: ${r}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE r)
if(r)
  message(FATAL_ERROR "consumer run failed: ${r}")
endif()
