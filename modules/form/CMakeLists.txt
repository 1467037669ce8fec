# grainshape::form — OBBs, fitted ellipsoids, bounding/inscribed spheres, orientation tensor, form
# indices and classes. CGAL only in obb_cgal.cpp, bounding_sphere.cpp, inscribed_sphere.cpp and inscribed_delaunay.cpp.
find_package(CGAL REQUIRED)
# A second find_package(CGAL) (core ran the first) returns before adding CGAL's module directory to
# CMAKE_MODULE_PATH, so include the file by its full path (CGAL_MODULES_DIR is set before that return).
include(${CGAL_MODULES_DIR}/CGAL_Eigen3_support.cmake)

grainshape_add_module(NAME form
  SOURCES
    src/obb.cpp
    src/obb_cgal.cpp
    src/ellipsoid_fit.cpp
    src/bounding_sphere.cpp
    src/inscribed_sphere.cpp
    src/inscribed_delaunay.cpp
    src/orientation_tensor.cpp
    src/form_indices.cpp
    src/characterise.cpp
  PRIVATE_LIBS CGAL::CGAL CGAL::Eigen3_support)
