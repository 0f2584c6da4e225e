add_executable(curvefold-deform main.cpp)
target_link_libraries(curvefold-deform PRIVATE cf_deform CLI11::CLI11 cf_warnings)
