# pattern: crease patterns read from SVG and FOLD, flattened to polylines in mm.
find_package(pugixml REQUIRED)
add_library(cf_pattern STATIC
  crease_pattern.cpp
  curve_flattening.cpp
  fold_edge_chains.cpp
  fold_reader.cpp
  read_pattern.cpp
  svg_classification.cpp
  svg_color.cpp
  svg_illustrator_size.cpp
  svg_number.cpp
  svg_path.cpp
  svg_reader.cpp
  svg_style.cpp
  svg_transform.cpp)
target_include_directories(cf_pattern PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_pattern PUBLIC cf_io cf_util Eigen3::Eigen PRIVATE pugixml::pugixml cf_warnings)
