# The frame every tool's main runs in: option checks with one wording, and
# one mapping from what went wrong to a line on stderr and an exit status.
add_library(cf_app STATIC app_main.cpp option_checks.cpp)
target_include_directories(cf_app PUBLIC ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(cf_app PUBLIC cf_util CLI11::CLI11 PRIVATE cf_warnings)
