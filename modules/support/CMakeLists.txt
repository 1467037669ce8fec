# grainshape_support — private helpers shared by the modules (header-only; not installed, not exported):
# every module links it PRIVATE through $<BUILD_INTERFACE:...> (cmake/grainshape_module.cmake), so neither
# shared nor static packages refer to it.
add_library(grainshape_support INTERFACE)
target_include_directories(grainshape_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(grainshape_support INTERFACE cxx_std_20)
