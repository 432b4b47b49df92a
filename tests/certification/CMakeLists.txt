# Certification: Krawczyk's test of a solved pose, its rules, the certificate shared by
# neighbouring rows, and the error bound `tmbs pose` prints.
tmbs_add_subject_tests(TARGETS targets)
# certification_test also checks the core's private enclosure of Krawczyk's operator.
target_include_directories(certification_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
