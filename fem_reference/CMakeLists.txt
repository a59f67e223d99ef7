# cs_fem: the explicit updated-Lagrangian FEM reference solver on deal.II
# deal.II appears only here, and only in src/mesh_io.cpp: every
# public header is deal.II-free, so the CLI, the tests and the benchmarks
# compile without deal.II's headers.
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)

# The explicit solver is split by responsibility (src/solver_state.hpp lists
# the files); src/explicit_solver.cpp is where a reader starts.
add_library(cs_fem STATIC
  src/fem_options.cpp
  src/problem.cpp
  src/explicit_solver.cpp
  src/element_kernel.cpp
  src/contact.cpp
  src/contact_search.cpp
  src/erosion.cpp
  src/time_step.cpp
  src/energies.cpp
  src/absorbing_layer.cpp
  src/heat_conduction.cpp
  src/rezone.cpp
  src/remesh.cpp
  src/remesh_body.cpp
  src/remesh_geometry.cpp
  src/field_transfer.cpp
  src/quad_mesher.cpp
  src/solver_queries.cpp
  src/solver_output.cpp
  src/checkpoint.cpp
  src/mesh_io.cpp
  src/run.cpp
)
add_library(cs::fem ALIAS cs_fem)
target_include_directories(cs_fem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# deal_ii_setup_target() links deal.II with the plain target_link_libraries()
# signature, which CMake refuses to mix with any keyword form on one target.
# So cs_common is linked plainly too (for a library that is the transitive,
# PUBLIC link), and the project's warning set is applied PRIVATE as compile
# options read from cs_warnings, so it does not leak into consumers.
# deal_ii_setup_target() adds deal.II's include directories as SYSTEM (the
# project's -Wconversion/-Wshadow stay silent inside deal.II headers) and
# deal.II's flags as PUBLIC compile options (-std=c++17, the project's
# standard, and -O2, raised again to -O3 below for the element loop).
# gmsh (Debian's libgmsh-dev, the library deal.II 9.4 is built with) meshes
# the remesh's new bodies: src/quad_mesher.cpp is its one user.
find_library(GMSH_LIBRARY gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
target_include_directories(cs_fem PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(cs_fem cs_common hdf5::hdf5 ${GMSH_LIBRARY})
target_compile_options(cs_fem PRIVATE $<TARGET_PROPERTY:cs_warnings,INTERFACE_COMPILE_OPTIONS>)
deal_ii_setup_target(cs_fem)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(cs_fem PRIVATE -O3)
endif()
# deal.II adds -Wmissing-braces, which flags std::array brace elision.
target_compile_options(cs_fem PRIVATE -Wno-missing-braces)
