# The listing rebuilt as FORTRAN (tmbs_kinematics.f: Appendix B; subroutines.f: Appendix D)
# and the helper config_bits.f. VAX FORTRAN's DCOSD and DSIND (-fdec-math), its static,
# zeroed variables (-fno-automatic -finit-local-zero), one rounding per operation
# (-ffp-contract=off: no fused multiply-add on a machine that has one), the listing's legacy
# forms (-std=legacy), the same optimisation for every build type; and no sanitizers (the
# asan preset's linker flags are for tmbs's own code).
string(REGEX REPLACE "-fsanitize=[^ ]*" "" CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS}")
set(flags -std=legacy -fdec-math -fno-automatic -finit-local-zero -ffp-contract=off -O2 -w)
set(double -fdefault-real-8 -fdefault-double-8)
# The oracle: double precision, as the port computes.
add_executable(tmbs_listing tmbs_kinematics.f subroutines.f)
target_compile_options(tmbs_listing PRIVATE ${flags} ${double})
# For the record: the listing in single precision, as the report ran it.
add_executable(tmbs_listing_single tmbs_kinematics.f subroutines.f)
target_compile_options(tmbs_listing_single PRIVATE ${flags})
# CONFIG's joints and DCOSD, DSIND to the bit, for the default platform's test.
add_executable(tmbs_listing_config config_bits.f subroutines.f)
target_compile_options(tmbs_listing_config PRIVATE ${flags} ${double})
