# SPH solver tests: unit (one component), verification (analytic
# answers: conservation, wave speed, Hugoniot, elastic rebound), regression
# (whole seed-case runs through cs::sph::run). Coarse resolutions keep the
# whole suite well under four minutes in Release on two cores.
cs_add_gtest(test_sph_unit
  SOURCES unit/sph_kernel_test.cpp unit/sph_options_test.cpp unit/sph_lattice_test.cpp
          unit/sph_contact_test.cpp unit/sph_pair_work_test.cpp
          unit/sph_segment_contact_test.cpp
  LIBS cs_sph LABELS unit)
cs_add_gtest(test_sph_verification
  SOURCES verification/sph_conservation_test.cpp verification/sph_wave_speed_test.cpp
          verification/sph_planar_impact_test.cpp verification/sph_elastic_rebound_test.cpp
          verification/sph_summation_density_test.cpp verification/sph_xsph_test.cpp
          verification/sph_balsara_test.cpp verification/sph_av_limiter_test.cpp
          verification/sph_axisymmetric_test.cpp
          verification/sph_heat_conduction_test.cpp

  LIBS cs_sph LABELS verification)
cs_add_gtest(test_sph_regression
  SOURCES regression/sph_seed_impact_test.cpp regression/sph_jet_tip_test.cpp
  LIBS cs_sph LABELS regression)
