# glasssim_core_tests: one binary for core/. Scene tests (GlassScenes.*, ThesisScenes.*) take minutes each: they
# are labelled slow and skip, visibly, under the unit label unless GLASSSIM_SLOW_TESTS=1.
add_executable(glasssim_core_tests
  body_rows_test.cpp
  body_shapes_test.cpp
  glass_viscosity_vft_test.cpp
  grip_reaction_test.cpp
  heat_conduction_oda_test.cpp
  kernels_muller2003_test.cpp
  neighbor_grid_test.cpp
  openmp_executor_test.cpp
  particle_fields_test.cpp
  pressure_wcsph_test.cpp
  radiation_stefan_boltzmann_test.cpp
  resolution_convergence_test.cpp
  rigid_pieces_carlson2004_test.cpp
  simulation_cpu_test.cpp
  simulation_implicit_viscosity_test.cpp
  stability_limits_test.cpp
  time_step_test.cpp
  step_lanes_test.cpp
  surface_particles_test.cpp
  surface_tension_akinci2013_test.cpp
  surface_tension_morris2000_test.cpp
  terms_test.cpp
  test_cloud.cpp
  thesis_scenes_test.cpp
  time_step_convergence_test.cpp
  tool_path_test.cpp
  tweezers_constriction_test.cpp
  viscosity_weiler2018_test.cpp
  viscosity_weiler2018_shear_wave_test.cpp
  wall_contact_coulomb_test.cpp
)
target_link_libraries(glasssim_core_tests PRIVATE glasssim_backends glasssim_analysis
  glasssim_test_headers GTest::gtest_main glasssim_warnings)
# The unit copies of the scene tests skip even where GLASSSIM_SLOW_TESTS=1 is exported, so that
# `ctest` (and make sanitize's `-L unit`) runs each scene once, as its slow.* test.
gtest_discover_tests(glasssim_core_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit ENVIRONMENT_MODIFICATION "GLASSSIM_SLOW_TESTS=unset:")
foreach(scene ThesisScenes.CoolingCube ThesisScenes.PullSpike GlassScenes.CoolingCube
        GlassScenes.PullSpike
        ImplicitViscosity.BodyAtAMillionPascalSecondsHoldsItsShapeForASecond
        RigidPiecesCarlson2004.ANinetyPercentRigidBodyCostsLessThanAHotOne
        SurfaceTensionAkinci2013.RoundsAProlateDropThatMorrisLeavesAsItIs
        SurfaceTensionAkinci2013.ADropAtRestStaysAtRest
        SurfaceTensionAkinci2013.LaplacePressureOfADropAtRestAndTheLatticeStiffness
        SurfaceTensionAkinci2013.TheLatticeHoldsTheDropAtTwoSpacingsNotAtThree
        SurfaceTensionAkinci2013.LaplaceCalibrationAtThreeSpacings
        SurfaceTensionAkinci2013.RelaxesNearTheLinearRateAtThreeSpacings)
  add_test(NAME slow.${scene} COMMAND glasssim_core_tests --gtest_filter=${scene}*)
  # COST: ctest -j starts the minutes-long scenes first, so that the short tests fill the other
  # core around them instead of a scene running alone at the end (a fresh clone has no cost data).
  set_tests_properties(slow.${scene} PROPERTIES LABELS slow TIMEOUT 900 COST 300
                       ENVIRONMENT "GLASSSIM_SLOW_TESTS=1")
endforeach()
