# grainshape::analysis — the whole characterisation of a particle in one call (checks, repair, mass
# properties, hull, form, curvature, roundness, angularity, roughness), each shared piece computed once.
# No CGAL here: it only calls the modules below it. nlohmann-json renders the JSON (header-only, private).
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED) # the parallel, in-order pipeline (src/ordered_parallel.cpp)
grainshape_add_module(NAME analysis
  SOURCES
    src/analyse_particle.cpp
    src/particle_json.cpp
    src/ordered_parallel.cpp
    src/analyse_sample.cpp
    src/sample_statistics.cpp
  PRIVATE_LIBS nlohmann_json::nlohmann_json TBB::tbb)
