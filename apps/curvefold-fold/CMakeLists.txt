add_executable(curvefold-fold main.cpp)
target_link_libraries(curvefold-fold PRIVATE cf_fold cf_app cf_warnings)
