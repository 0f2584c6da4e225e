cf_add_module_test(mesh
  arc_fold_strain_test.cpp
  corpus_test.cpp
  crease_mesh_test.cpp
  curl_fold_strain_test.cpp
  curve_points_test.cpp
  curvefold_mesh_cli_test.cpp
  mesh_invariants.cpp)
# The arc test folds a mesh to measure its discretisation strain, the curl
# test a hub's with its curls as drawn and as chords.
target_link_libraries(mesh_tests PRIVATE cf_fold)
# The command-line tests run the tool itself.
add_dependencies(mesh_tests curvefold-mesh)
# The independent length check: svgelements measures the SVGs' red and blue
# strokes (less stretches drawn twice, plus the gaps the merge tolerance
# closes), compared with mesh.fold's mountain and valley edges: within 0.1%
# for every file, plus the moves of gathered ends and the length curls'
# chords took, as the summary reports them (HexSpiralTess, the closest,
# -0.110% / -0.127% against 0.143% / 0.147% allowed: the chords of its small
# spirals, bounded by the flattening's length rule, and the 115 hooks its
# curve ends draw within the snap distance of a hub, now chords; see
# lib/mesh/README.md, "Sheet"). The python3 on PATH, the one scripts/deps
# installs svgelements for; exit 77 (skipped) without it.
add_test(NAME mesh.svg_lengths
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/svg_lengths.py --mesh $<TARGET_FILE:curvefold-mesh>
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/svg_lengths --tolerance 0.001
          ${PROJECT_SOURCE_DIR}/../shared/corpus ${PROJECT_SOURCE_DIR}/patterns
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(mesh.svg_lengths PROPERTIES SKIP_RETURN_CODE 77 LABELS mesh)
# The same check on drawings of curves ending tangent on a straight valley or
# the sheet's edge, too gentle for a 4-degree chord within the snap distance
# (tangent_ends/: SVG arcs of R 100 and 200 mm on 100 and 400 mm sheets, at a
# vertex, a dangling end, part-way along the line and on the edge; R 1000 mm
# in 1 mm chords). Main's build lost the stretch the alongside rule moved onto
# the line: 7 of the 8 files disagree there (-7.1% to -16.7% of the arc).
add_test(NAME mesh.svg_lengths_tangent_ends
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/svg_lengths.py --mesh $<TARGET_FILE:curvefold-mesh>
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/svg_lengths_tangent_ends --tolerance 0.001
          ${CMAKE_CURRENT_SOURCE_DIR}/tangent_ends
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(mesh.svg_lengths_tangent_ends PROPERTIES SKIP_RETURN_CODE 77 LABELS mesh)
