# render: the path tracer and its materials. Only this module sees Embree; its
# types stay in .cpp files. EXR files are read and written through io.
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)

set(CF_RENDER_SOURCES
  accel.cpp
  camera.cpp
  diffuse_bsdf.cpp
  exr_output.cpp
  film.cpp
  integrator.cpp
  lights.cpp
  microfacet.cpp
  multipole.cpp
  paper_bsdf.cpp
  paper_single_scattering.cpp
  paper_table.cpp
  png_output.cpp
  scene.cpp
  scene_lights.cpp
  scene_materials.cpp
  scene_objects.cpp
  texture.cpp)

add_library(cf_render STATIC ${CF_RENDER_SOURCES})
target_include_directories(cf_render PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_render
  PUBLIC cf_io cf_util Eigen3::Eigen
  PRIVATE embree TBB::tbb PNG::PNG cf_warnings)
# sqrt inlined as one instruction instead of a call guarded for errno (the
# same correctly rounded result); nothing here reads errno. The library is
# built -fPIC (CMAKE_POSITION_INDEPENDENT_CODE) but only ever linked
# statically, so no one interposes its symbols: -fno-semantic-interposition
# lets GCC inline and clone its global functions within a file (the paper
# BSDF's helpers), -2.3 % instructions on the paper scene, the same bits.
target_compile_options(cf_render PRIVATE -fno-math-errno -fno-semantic-interposition)
