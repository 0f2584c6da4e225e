# io: the files between stages (FOLD, OBJ). Stage libraries meet here.
add_library(cf_io STATIC
  fold_document.cpp
  json.cpp
  obj_file.cpp
  output_diff.cpp)
target_include_directories(cf_io PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_io PUBLIC cf_util Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json cf_warnings)
