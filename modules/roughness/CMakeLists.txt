# grainshape::roughness — height maps and profiles, their readers and writers, form removal, ISO 16610
# Gaussian filters, ISO 25178-2 / ISO 21920-2 parameters, and roughness of a particle mesh's own surface.
# FFTW (filters, autocorrelation), libzip and pugixml (X3P) are private: linked by full path so that a
# static build's exported target needs no imported targets of theirs.
find_path(GRAINSHAPE_FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(GRAINSHAPE_FFTW3_LIBRARY fftw3 REQUIRED)
find_path(GRAINSHAPE_ZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(GRAINSHAPE_ZIP_LIBRARY zip REQUIRED)
find_path(GRAINSHAPE_PUGIXML_INCLUDE_DIR pugixml.hpp REQUIRED)
find_library(GRAINSHAPE_PUGIXML_LIBRARY pugixml REQUIRED)

grainshape_add_module(NAME roughness
  SOURCES
    src/height_map.cpp
    src/x3p.cpp
    src/metropro.cpp
    src/grid_text.cpp
    src/xyz.cpp
    src/profile_text.cpp
    src/gwyddion_text.cpp
    src/al3d.cpp
    src/sensofar_plu.cpp
    src/digital_surf_sur.cpp
    src/nanofocus_nms.cpp
    src/truemap_tmd.cpp
    src/frt.cpp
    src/nanoscope.cpp
    src/molecular_imaging_mi.cpp
    src/wyko_opd.cpp
    src/hfm.cpp
    src/bruker_opdx.cpp
    src/gwyddion_gwy.cpp
    src/surface_io.cpp
    src/form_removal.cpp
    src/gaussian_filter.cpp
    src/robust_gaussian_filter.cpp
    src/areal_parameters.cpp
    src/profile_parameters.cpp
    src/roughness_chain.cpp
    src/particle_roughness.cpp
    src/internal/text_io.cpp
    src/internal/reader_util.cpp
    src/internal/md5.cpp
    src/internal/fft.cpp
  PRIVATE_LIBS ${GRAINSHAPE_FFTW3_LIBRARY} ${GRAINSHAPE_ZIP_LIBRARY} ${GRAINSHAPE_PUGIXML_LIBRARY})
target_include_directories(grainshape_roughness SYSTEM PRIVATE
  ${GRAINSHAPE_FFTW3_INCLUDE_DIR} ${GRAINSHAPE_ZIP_INCLUDE_DIR} ${GRAINSHAPE_PUGIXML_INCLUDE_DIR})
