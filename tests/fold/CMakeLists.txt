cf_add_module_test(fold
  fold_mesh_test.cpp
  crease_units_test.cpp
  fold_metrics_test.cpp
  fold_sequence_test.cpp
  fold_run_test.cpp
  fold_corpus_test.cpp
  fold_fidelity_test.cpp
  fold_hold_test.cpp
  fold_branch_test.cpp
  fold_drive_free_test.cpp
  fold_drive_sets_test.cpp
  fold_outcome_test.cpp
  fold_edge_chain_drive_test.cpp
  fold_converged_test.cpp
  fold_sub_step_test.cpp
  compound_path_lines_test.cpp
  joined_pieces_test.cpp)
# fold_run_test runs curvefold-fold and reads its report.json; fold_corpus_test
# meshes drawn patterns with curvefold-mesh first.
target_link_libraries(fold_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(fold_tests curvefold-fold curvefold-mesh)
# Under the sanitizers: every fold test but the long folds (each > 1 s in a
# release build).
cf_add_sanitize_subset(fold
  "Patterns/DrawnPattern.*:Fidelity.MiuraOriPatchFollowsItsKinematicsAtEveryStep:Fidelity.DegreeFourVertexFollowsItsClosedFormAtEveryStep:FoldSequence.ConcentricPleatsFoldWithinATenthOfAPercentStrain:FoldSequence.ACurvedCreaseFoldsTo90DegreesWithSmallStrain:Fidelity.RigidCreasesHoldEveryCreaseAtTheDrivingAngle:FoldRun.ResumeAfterAStopOrAKillGivesTheSameBytes:FoldSubStep.*:FoldConverged.*")
