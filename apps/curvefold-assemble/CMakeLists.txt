add_executable(curvefold-assemble main.cpp)
target_link_libraries(curvefold-assemble PRIVATE cf_io cf_app cf_warnings)
