# mesh: crease pattern -> constrained Delaunay triangle mesh (CGAL, in
# sheet_triangulation.cpp only).
find_package(CGAL REQUIRED)
add_library(cf_mesh STATIC
  angle_smoothing.cpp
  cleaned_curls.cpp
  crease_mesh.cpp
  curve_points.cpp
  gathered_ends.cpp
  joined_junctions.cpp
  merged_points.cpp
  mesh_size.cpp
  opened_cusps.cpp
  segment_soup.cpp
  sheet_triangulation.cpp
  short_ends.cpp
  snaps.cpp
  tangent_touch.cpp)
target_include_directories(cf_mesh PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_mesh PUBLIC cf_pattern cf_io cf_util Eigen3::Eigen PRIVATE CGAL::CGAL cf_warnings)
