# cs_sph: the 2D plane-strain solid SPH solver.
add_library(cs_sph
  src/sph_options.cpp
  src/particle_system.cpp
  src/lattice.cpp
  src/neighbor_search.cpp
  src/contact.cpp
  src/contact_bonds.cpp
  src/segment_contact.cpp
  src/rigid_wall.cpp
  src/solver.cpp
  src/integration.cpp
  src/stress_update.cpp
  src/momentum_update.cpp
  src/heat_conduction.cpp
  src/impact_setup.cpp
  src/material_points.cpp
  src/frame_writer.cpp
  src/run.cpp
)
add_library(cs::sph ALIAS cs_sph)
target_include_directories(cs_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cs_sph
  PUBLIC cs_common OpenMP::OpenMP_CXX
  PRIVATE cs_warnings hdf5::hdf5 MPI::MPI_C)
# The pair loops (stress_update.cpp, momentum_update.cpp, XSPH) are written
# branch-free for SIMD lanes that gather the neighbours. -fno-math-errno lets
# std::sqrt vectorise (errno is never read). With CS_NATIVE_ARCH the loops use
# the build machine's AVX2 gathers: on the 2-core development machine (AMD EPYC,
# AVX-512) 256-bit vectors ran the peer deck 1.32× faster than the previous
# scalar loops, 512-bit ones no faster, and plain SSE2 0.83× as fast.
# -fno-trapping-math lets the kernel's two polynomial pieces both be computed
# and one selected in the velocity-gradient pass: without it GCC 12 will not
# speculate the outer piece's division, keeps a branch there, and on a CPU
# without AVX-512 masking leaves that whole loop scalar (Zen 3: 49 % of the
# peer deck's step in a scalar loop). No FP exception flag is ever read.
target_compile_options(cs_sph PRIVATE -fno-math-errno -fno-trapping-math
  $<$<BOOL:${CS_NATIVE_ARCH}>:-march=native -mprefer-vector-width=256>)
