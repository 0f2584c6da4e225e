# deform: PriMo shape editing (curvefold-deform): triangle meshes in any
# OpenMesh format, fixed regions and rigid handles, the scramble demo.
find_package(OpenMesh REQUIRED)

add_library(cf_deform STATIC
  deform_constraints.cpp
  deform_report.cpp
  deformed_shape.cpp
  demo_meshes.cpp
  rigid_alignment.cpp
  scramble.cpp
  triangle_mesh_file.cpp)
target_include_directories(cf_deform PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(cf_deform
  PUBLIC cf_primo cf_io cf_util Eigen3::Eigen
  PRIVATE OpenMeshCore OpenMeshTools cf_warnings)
target_compile_definitions(cf_deform PRIVATE _USE_MATH_DEFINES)
