# cs_common: the materials library, case decks, result records and the I/O both
# solvers share. No deal.II here (DESIGN.md).
add_library(cs_common
  src/johnson_cook.cpp
  src/material_params.cpp
  src/material_model.cpp
  src/material_library.cpp
  src/hugoniot.cpp
  src/deck_reader.cpp
  src/case_deck.cpp
  src/result_record.cpp
  src/time_series.cpp
)
add_library(cs::common ALIAS cs_common)
target_include_directories(cs_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cs_common
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
         OpenMP::OpenMP_CXX
  PRIVATE cs_warnings hdf5::hdf5 MPI::MPI_C OpenSSL::Crypto)

# Provenance baked in at configure time (result record, DESIGN.md).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE CS_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CS_GIT_COMMIT)
  set(CS_GIT_COMMIT "unknown")
endif()
target_compile_definitions(cs_common PRIVATE
  CS_GIT_COMMIT="${CS_GIT_COMMIT}" CS_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  CS_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
