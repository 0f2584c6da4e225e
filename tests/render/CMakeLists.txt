cf_add_module_test(render
  accel_test.cpp
  microfacet_test.cpp
  multipole_test.cpp
  paper_bsdf_test.cpp
  camera_lights_test.cpp
  integrator_test.cpp
  output_test.cpp
  scene_test.cpp
  shading_test.cpp
  texture_test.cpp)

# The output tests read EXR files back with OpenEXR itself (what other tools
# see), and the scene tests run the command-line tool.
find_package(OpenEXR REQUIRED)
target_link_libraries(render_tests PRIVATE OpenEXR::OpenEXR)
add_dependencies(render_tests curvefold-render)

# Under the sanitizers: every render test but the long statistical ones (each
# > 1 s in a release build); the fast BSDF, integrator and output tests stay.
cf_add_sanitize_subset(render
  "PaperBsdf.ChiSquareSamplingMatchesPdf:PaperBsdf.WhiteFurnaceNeverGainsEnergy:ShadingTest.ChoosingLightsByPowerConvergesFasterThanUniformly:PaperBsdf.LobeAlbedosMatchIntegrals:CliErrorTest.ShippedScenesNeedAGivenOrGeneratedMesh:PaperBsdf.PdfIntegratesToAtMostOne:PaperBsdf.SampleWeightIsEvalCosOverPdf:PaperBsdf.AbsorptionRemovesEnergy:PaperBsdf.Reciprocal:PaperBsdf.WhiteFurnaceIsOneWithoutAbsorption:Multipole.ProfileIntegratesToTotals")
