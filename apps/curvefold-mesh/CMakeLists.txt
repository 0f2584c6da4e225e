add_executable(curvefold-mesh main.cpp)
target_link_libraries(curvefold-mesh PRIVATE cf_mesh cf_pattern cf_io cf_app cf_warnings)
target_compile_definitions(curvefold-mesh PRIVATE CF_VERSION="${PROJECT_VERSION}")
