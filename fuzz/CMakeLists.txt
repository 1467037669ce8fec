# libFuzzer harnesses for the mesh, point-cloud and height-data readers (docs/core.md, "Fuzzing";
# docs/roughness.md for the height formats). A standalone
# project, not part of the default build or of ctest:
#   fuzz/build.sh            (configures build-fuzz/ with clang++-14 and builds every harness)
# The reader sources are compiled here again with coverage instrumentation and ASan + UBSan.
cmake_minimum_required(VERSION 3.20)
project(grainshape_fuzz CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_path(NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
find_path(ZIP_INCLUDE_DIR zip.h REQUIRED)
find_library(ZIP_LIBRARY zip REQUIRED)
find_path(PUGIXML_INCLUDE_DIR pugixml.hpp REQUIRED)
find_library(PUGIXML_LIBRARY pugixml REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The readers and the helpers they share (io.cpp holds the dispatcher, read_file, finalize, ...).
add_library(fuzz_readers STATIC
  ${ROOT}/modules/core/src/io.cpp
  ${ROOT}/modules/core/src/io_stl.cpp
  ${ROOT}/modules/core/src/io_obj.cpp
  ${ROOT}/modules/core/src/io_ply.cpp
  ${ROOT}/modules/core/src/io_off.cpp
  ${ROOT}/modules/core/src/io_assimp.cpp
  ${ROOT}/modules/core/src/io_gltf.cpp
  ${ROOT}/modules/core/src/io_3mf.cpp
  ${ROOT}/modules/core/src/internal/weld.cpp
  ${ROOT}/modules/imaging/src/point_cloud_io.cpp)
target_include_directories(fuzz_readers PUBLIC ${ROOT}/modules/core/include ${ROOT}/modules/core/src
  ${ROOT}/modules/imaging/include ${ROOT}/modules/imaging/src)
target_include_directories(fuzz_readers SYSTEM PRIVATE ${NLOHMANN_JSON_INCLUDE_DIR} ${ZIP_INCLUDE_DIR} ${PUGIXML_INCLUDE_DIR})
target_compile_options(fuzz_readers PUBLIC ${SANITIZE} -g -O1)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen assimp::assimp ${ZIP_LIBRARY} ${PUGIXML_LIBRARY})
target_compile_definitions(fuzz_readers PUBLIC GRAINSHAPE_SOURCE_DIR="${ROOT}")
# glTF/3MF instancing limit (2^25 vertices and triangles beyond what the file stores) lowered to 2^20:
# a 10 KiB file just under the real limit takes ~10 s under ASan, which libFuzzer reports as a timeout.
target_compile_definitions(fuzz_readers PRIVATE "GRAINSHAPE_MAX_INSTANCED_ELEMENTS=(std::uint64_t{1} << 20)")

foreach(f gltf 3mf ply obj xyz)
  add_executable(fuzz_${f} fuzz_${f}.cpp)
  target_link_libraries(fuzz_${f} PRIVATE fuzz_readers)
  target_compile_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer ${SANITIZE})
  if(f STREQUAL "3mf")
    target_link_libraries(fuzz_${f} PRIVATE z)
  endif()
endforeach()

# The height-data readers of the roughness module (docs/roughness.md, "Readers and writers"): one harness per
# format, the same source with the file extension compiled in (formats without a signature go by extension).
add_library(fuzz_surface_readers STATIC
  ${ROOT}/modules/roughness/src/height_map.cpp
  ${ROOT}/modules/roughness/src/x3p.cpp
  ${ROOT}/modules/roughness/src/metropro.cpp
  ${ROOT}/modules/roughness/src/grid_text.cpp
  ${ROOT}/modules/roughness/src/xyz.cpp
  ${ROOT}/modules/roughness/src/profile_text.cpp
  ${ROOT}/modules/roughness/src/gwyddion_text.cpp
  ${ROOT}/modules/roughness/src/al3d.cpp
  ${ROOT}/modules/roughness/src/sensofar_plu.cpp
  ${ROOT}/modules/roughness/src/digital_surf_sur.cpp
  ${ROOT}/modules/roughness/src/nanofocus_nms.cpp
  ${ROOT}/modules/roughness/src/truemap_tmd.cpp
  ${ROOT}/modules/roughness/src/frt.cpp
  ${ROOT}/modules/roughness/src/nanoscope.cpp
  ${ROOT}/modules/roughness/src/molecular_imaging_mi.cpp
  ${ROOT}/modules/roughness/src/wyko_opd.cpp
  ${ROOT}/modules/roughness/src/bruker_opdx.cpp
  ${ROOT}/modules/roughness/src/gwyddion_gwy.cpp
  ${ROOT}/modules/roughness/src/hfm.cpp
  ${ROOT}/modules/roughness/src/surface_io.cpp
  ${ROOT}/modules/roughness/src/internal/text_io.cpp
  ${ROOT}/modules/roughness/src/internal/reader_util.cpp
  ${ROOT}/modules/roughness/src/internal/md5.cpp)
target_include_directories(fuzz_surface_readers PUBLIC ${ROOT}/modules/roughness/include ${ROOT}/modules/roughness/src
  ${ROOT}/modules/core/include)
target_include_directories(fuzz_surface_readers SYSTEM PRIVATE ${ZIP_INCLUDE_DIR} ${PUGIXML_INCLUDE_DIR})
target_compile_options(fuzz_surface_readers PUBLIC ${SANITIZE} -g -O1)
target_compile_options(fuzz_surface_readers PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_surface_readers PUBLIC Eigen3::Eigen ${ZIP_LIBRARY} ${PUGIXML_LIBRARY})
foreach(ext al3d plu sur nms frt di mi opd opdx gwy tmd hfm txt x3p dat)
  add_executable(fuzz_surface_${ext} fuzz_surface.cpp)
  target_compile_definitions(fuzz_surface_${ext} PRIVATE FUZZ_SURFACE_EXT="${ext}")
  target_link_libraries(fuzz_surface_${ext} PRIVATE fuzz_surface_readers)
  target_compile_options(fuzz_surface_${ext} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_surface_${ext} PRIVATE -fsanitize=fuzzer ${SANITIZE})
endforeach()
