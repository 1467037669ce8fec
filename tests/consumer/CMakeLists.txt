# A separate project that uses an installed grainshape, as a researcher's own code would. CONSUMER_COMPONENT
# picks the one module it asks for and links (form, export or analysis): the package must bring in what
# that module needs (its modules and, for a static build, its private libraries) and nothing else.
cmake_minimum_required(VERSION 3.25)
project(grainshape_consumer LANGUAGES CXX)
set(CONSUMER_COMPONENT form CACHE STRING "form | export | analysis")
find_package(grainshape REQUIRED COMPONENTS ${CONSUMER_COMPONENT})
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grainshape::${CONSUMER_COMPONENT})
string(TOUPPER ${CONSUMER_COMPONENT} _component)
target_compile_definitions(consumer PRIVATE CONSUMER_${_component})
