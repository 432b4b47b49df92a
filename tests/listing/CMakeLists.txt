# The listing as the test oracle (tests/listing/README.md): PROGRAM TMBS_KINEMATICS and its
# subroutines rebuilt as FORTRAN from the report's OCR, compiled with Debian's gfortran in
# double precision (the oracle of the menu) and in single precision (for the record), and a
# GoogleTest executable that pipes the same generated answers into both the menu and the
# listing and compares the transcripts. Fortran is enabled here only, where the tests are built.
include(CheckLanguage)
check_language(Fortran)
if(NOT CMAKE_Fortran_COMPILER)
  # Not a silent skip: the configure step warns, and a test fails with the same words, so a CI
  # run without gfortran is red.
  set(missing "gfortran (a Fortran compiler) is not installed, so the listing oracle in "
              "tests/listing cannot be built: install it with scripts/install-deps.sh (Debian "
              "package gfortran) and configure again")
  string(CONCAT missing ${missing})
  message(WARNING "tmbs: ${missing}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gfortran_missing.cmake
       "message(FATAL_ERROR \"${missing}\")\n")
  add_test(NAME listing.gfortran_missing
           COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/gfortran_missing.cmake)
  return()
endif()
enable_language(Fortran)

# The listing's executables, without the sanitizers of the asan preset (they test tmbs, and
# the listing is not tmbs): fortran/CMakeLists.txt.
add_subdirectory(fortran)

tmbs_add_test(listing_test
              SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/listing_oracle_test.cpp
                      ${CMAKE_CURRENT_SOURCE_DIR}/single_precision_test.cpp
              LABELS listing)
target_compile_definitions(
  listing_test PRIVATE TMBS_LISTING_EXECUTABLE="$<TARGET_FILE:tmbs_listing>"
                       TMBS_LISTING_SINGLE_EXECUTABLE="$<TARGET_FILE:tmbs_listing_single>"
                       TMBS_LISTING_CONFIG_EXECUTABLE="$<TARGET_FILE:tmbs_listing_config>")
add_dependencies(listing_test tmbs_listing tmbs_listing_single tmbs_listing_config)
