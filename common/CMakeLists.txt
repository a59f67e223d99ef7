# cs_common: the materials library, case decks, result records and the I/O both
# solvers share. No deal.II here (DESIGN.md).
add_library(cs_common
  src/cohesive_law.cpp
  src/johnson_cook.cpp
  src/material_params.cpp
  src/material_model.cpp
  src/material_library.cpp
  src/hugoniot.cpp
  src/deck_reader.cpp
  src/case_deck.cpp
  src/deck_materials.cpp
  src/result_record.cpp
  src/time_series.cpp
  src/text_output.cpp
  src/io/checkpoint.cpp
  src/io/sha256.cpp
  src/io/point_frames.cpp
  src/impact/impact_checkpoint.cpp
  src/impact/impact_metrics.cpp
  src/impact/impact_outcome.cpp
  src/impact/impact_run.cpp
  src/impact/impact_series.cpp
  src/impact/material_point_frames.cpp
  src/impact/progress_display.cpp
  src/impact/run_size.cpp
  src/impact/run_validity.cpp
)
add_library(cs::common ALIAS cs_common)
target_include_directories(cs_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cs_common
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
         OpenMP::OpenMP_CXX
  PRIVATE cs_warnings hdf5::hdf5 MPI::MPI_C OpenSSL::Crypto)

# Provenance (result record, DESIGN.md): the git commit is refreshed at every
# build by cmake/git_version.cmake; build type and compiler at configure time.
set(cs_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(cs_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${cs_generated}/cs_git_version.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${cs_generated}/cs_git_version.hpp
  COMMENT "git commit for provenance")
add_dependencies(cs_common cs_git_version)
target_include_directories(cs_common PRIVATE ${cs_generated})
target_compile_definitions(cs_common PRIVATE
  CS_VERSION="${PROJECT_VERSION}"
  CS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  CS_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
