# Assembly modes: all real modes of a set of lengths (Dietmaier's 40-mode case, random
# geometries, the TMBS's mirror pairs), their certificates and order, the stored start roots
# of the TMBS, and `tmbs assemblies`.
tmbs_add_subject_tests()
# The stored start roots' and the geometry path's tests read the core's private header of the
# assembly homotopy.
target_include_directories(stored_start_roots_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_include_directories(geometry_path_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
