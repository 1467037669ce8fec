# grainshape::imaging — labelled 3-D images (MetaImage, TIFF, NRRD), tetrahedral meshes and point clouds
# to closed surfaces (particles).
# zlib is confined to src/internal/raw_data.cpp and slice_reader.cpp, libtiff to src/image_io_tiff.cpp, CGAL to
# src/surface_reconstruction.cpp (point clouds).
find_package(ZLIB REQUIRED)
find_package(TIFF REQUIRED)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED) # labels meshed in parallel (src/label_surfaces_streamed.cpp)
include(${CGAL_MODULES_DIR}/CGAL_Eigen3_support.cmake) # jet fitting needs CGAL_EIGEN3_ENABLED

grainshape_add_module(NAME imaging
  SOURCES
    src/image_io.cpp
    src/image_io_metaimage.cpp
    src/image_io_nrrd.cpp
    src/image_io_tiff.cpp
    src/label_surfaces.cpp
    src/label_surfaces_streamed.cpp
    src/smooth_indicator.cpp
    src/load_particles.cpp
    src/tet_mesh.cpp
    src/tet_mesh_io.cpp
    src/tet_mesh_gmsh.cpp
    src/tet_mesh_abaqus.cpp
    src/tet_mesh_vtk.cpp
    src/point_cloud_io.cpp
    src/surface_reconstruction.cpp
    src/internal/raw_data.cpp
    src/internal/slice_reader.cpp
  PRIVATE_LIBS ZLIB::ZLIB TIFF::TIFF TBB::tbb CGAL::CGAL CGAL::Eigen3_support)
