# util: the leaf every module uses. No third-party types.
add_library(cf_util STATIC
  atomic_file.cpp
  check.cpp
  depfile.cpp
  disjoint_sets.cpp
  error.cpp
  number_format.cpp
  progress.cpp
  resource_limit.cpp
  text.cpp)
target_include_directories(cf_util PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_util PRIVATE cf_warnings)
