add_executable(curvefold-deform main.cpp)
target_link_libraries(curvefold-deform PRIVATE cf_deform cf_app cf_warnings)
