# FEM reference solver (fem_reference/): unit and verification suites.
# Included by tests/CMakeLists.txt when the cs_fem target exists. The test
# sources include only deal.II-free headers of cs_fem; deal.II's link
# interface and flags come through cs_fem.
cs_add_gtest(test_fem_unit
  SOURCES unit/fem_options_test.cpp unit/fem_mesh_test.cpp unit/fem_erosion_test.cpp
          unit/fem_contact_geometry_test.cpp unit/fem_rezone_geometry_test.cpp
          unit/fem_remesh_geometry_test.cpp
  LIBS cs_fem LABELS unit)
cs_add_gtest(test_fem_verification
  SOURCES verification/fem_wave_speed_test.cpp verification/fem_planar_impact_test.cpp
          verification/fem_hertz_test.cpp verification/fem_energy_test.cpp
          verification/fem_seed_case_test.cpp verification/fem_cohesion_test.cpp
          verification/fem_erosion_impact_test.cpp verification/fem_taylor_bar_test.cpp
          verification/fem_heat_conduction_test.cpp verification/fem_contact_audit_test.cpp
          verification/fem_rezone_test.cpp verification/fem_remesh_test.cpp
  LIBS cs_fem cs_contact_audit LABELS verification)
# fem_erosion_impact_test.cpp reads frames.h5 with the (parallel) HDF5 C API,
# whose header includes mpi.h.
target_link_libraries(test_fem_verification PRIVATE hdf5::hdf5 MPI::MPI_C)
foreach(t test_fem_unit test_fem_verification)
  target_compile_options(${t} PRIVATE -Wno-missing-braces)
endforeach()
