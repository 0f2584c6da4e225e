add_executable(curvefold-diff main.cpp)
target_link_libraries(curvefold-diff PRIVATE cf_io cf_app cf_warnings)
