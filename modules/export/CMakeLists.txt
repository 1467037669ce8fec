# grainshape::export — particle and clump files for DEM and FEM codes (docs/export.md).
# One writer per target code. CGAL (Mesh_3) is confined to src/tetrahedralise_mesh3.cpp, the only
# Mesh_3 translation unit (~60 s and 3.2 GB to compile).
find_package(CGAL REQUIRED)

grainshape_add_module(NAME export
  SOURCES
    src/vtk.cpp
    src/yade.cpp
    src/yade_levelset.cpp
    src/lammps.cpp
    src/liggghts.cpp
    src/pfc.cpp
    src/edem.cpp
    src/mercurydpm.cpp
    src/lmgc90.cpp
    src/blazedem.cpp
    src/threedec.cpp
    src/abaqus.cpp
    src/targets.cpp
    src/tetrahedral_mesh.cpp
    src/tetrahedralise_mesh3.cpp
    src/internal/prepare.cpp
    src/internal/paths.cpp
  PRIVATE_LIBS CGAL::CGAL)
