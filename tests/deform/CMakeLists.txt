cf_add_module_test(deform
  deform_cli_test.cpp
  deform_constraints_test.cpp
  deformed_shape_test.cpp
  demo_meshes_test.cpp
  scramble_test.cpp
  triangle_mesh_file_test.cpp)
# deform_cli_test runs the tool and reads its JSON report.
target_link_libraries(deform_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(deform_tests curvefold-deform)
