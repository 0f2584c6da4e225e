add_executable(curvefold-assemble main.cpp)
target_link_libraries(curvefold-assemble PRIVATE cf_io CLI11::CLI11 cf_warnings)
