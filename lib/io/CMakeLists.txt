# io: the files between stages (FOLD, OBJ, EXR frames). Stage libraries meet here;
# OpenEXR, like nlohmann, stays in its .cpp files.
find_package(OpenEXR REQUIRED)
add_library(cf_io STATIC
  exr_diff.cpp
  exr_image.cpp
  exr_tiles.cpp
  fold_document.cpp
  json.cpp
  obj_file.cpp
  output_diff.cpp
  report_diff.cpp
  triangle_mesh_check.cpp)
target_include_directories(cf_io PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_io PUBLIC cf_util Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR cf_warnings)
