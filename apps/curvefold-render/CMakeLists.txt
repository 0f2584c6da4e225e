add_executable(curvefold-render main.cpp)
target_link_libraries(curvefold-render PRIVATE cf_render cf_app cf_warnings)
