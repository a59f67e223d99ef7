# cs_sph: the 2D plane-strain solid SPH solver (issue 3).
add_library(cs_sph
  src/sph_options.cpp
  src/particle_system.cpp
  src/lattice.cpp
  src/neighbor_search.cpp
  src/contact.cpp
  src/solver.cpp
  src/stress_update.cpp
  src/momentum_update.cpp
  src/impact_setup.cpp
  src/impact_metrics.cpp
  src/frame_writer.cpp
  src/progress_display.cpp
  src/run.cpp
)
add_library(cs::sph ALIAS cs_sph)
target_include_directories(cs_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cs_sph
  PUBLIC cs_common OpenMP::OpenMP_CXX
  PRIVATE cs_warnings hdf5::hdf5 MPI::MPI_C)
