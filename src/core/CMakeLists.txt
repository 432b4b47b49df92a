# The core: the report's equations in double precision, no I/O, Eigen only.
file(GLOB_RECURSE TMBS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_core STATIC ${TMBS_CORE_SOURCES})
add_library(tmbs::core ALIAS tmbs_core)
target_include_directories(tmbs_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tmbs_core PUBLIC Eigen3::Eigen PRIVATE tmbs_warnings)
target_compile_features(tmbs_core PUBLIC cxx_std_20)
# No floating-point contraction: the batched paths run in function clones for several
# instruction sets (with and without FMA), and every clone must give the same bits.
target_compile_options(tmbs_core PRIVATE -ffp-contract=off)
# The batched paths and actuator_lengths read no errno, so their sqrt may vectorise (and is
# one instruction, without the branch to the library for a negative argument).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fast/batch.cpp PROPERTIES COMPILE_OPTIONS
  -fno-math-errno)
# actuator_lengths passes 4-lane vectors to the always-inlined sin/cos kernel only; GCC and
# clang warn that the ABI of such vectors differs without AVX, which no call ever uses.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/kinematics/kinematics.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")
# The fast solver passes 8-lane vectors between functions of its own anonymous namespace;
# clang warns that their ABI differs with AVX-512 off, which cannot matter for functions no
# other translation unit calls.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fast/fast_forward_kinematics.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-psabi)
endif()
# The homotopy of the assembly modes multiplies complex numbers in its inner loop; their
# magnitudes are O(1) to O(1e8), so the textbook formula needs none of the C99 Annex G
# recovery of infinities and NaNs (a library call per product without this flag).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/assembly/assemblies.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/assembly/assembly_geometry_path.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/assembly/assembly_homotopy.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/assembly/assembly_start_system.cpp
                              PROPERTIES COMPILE_OPTIONS -fcx-fortran-rules)
endif()

tmbs_precompile_headers(tmbs_core)
