# grainshape_add_module(NAME <m> SOURCES ... [PUBLIC_LIBS <targets>] [PRIVATE_LIBS <targets>])
# Creates grainshape_<m>, its ALIAS grainshape::<m>, and its install/export set. It links the modules
# GRAINSHAPE_DEPS_<m> (the top-level CMakeLists.txt) lists, publicly.
function(grainshape_add_module)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  if(NOT DEFINED GRAINSHAPE_DEPS_${ARG_NAME})
    message(FATAL_ERROR "grainshape_add_module: no GRAINSHAPE_DEPS_${ARG_NAME} in the top-level CMakeLists.txt")
  endif()
  set(t grainshape_${ARG_NAME})
  add_library(${t} ${ARG_SOURCES})
  add_library(grainshape::${ARG_NAME} ALIAS ${t})
  # Installed libraries find the modules they need beside themselves, wherever the prefix is.
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${ARG_NAME} INSTALL_RPATH "$ORIGIN"
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_compile_features(${t} PUBLIC cxx_std_20)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic)
  foreach(d IN LISTS GRAINSHAPE_DEPS_${ARG_NAME})
    target_link_libraries(${t} PUBLIC grainshape::${d})
  endforeach()
  target_link_libraries(${t} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS} $<BUILD_INTERFACE:grainshape_support>)
  if(BUILD_SHARED_LIBS)
    # Private namespaces stay out of the dynamic symbol table (cmake/grainshape_exports.map).
    target_link_options(${t} PRIVATE "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/grainshape_exports.map")
    set_property(TARGET ${t} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/grainshape_exports.map)
  endif()
  grainshape_sanitize(${t})
  install(TARGETS ${t} EXPORT grainshape_${ARG_NAME}_targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT grainshape_${ARG_NAME}_targets NAMESPACE grainshape::
    FILE grainshape_${ARG_NAME}_targets.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainshape)
endfunction()

function(grainshape_sanitize target)
  if(GRAINSHAPE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
