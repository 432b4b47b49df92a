# Picture tests: GoogleTest cases that run the built tmbs's plots and check what each picture
# must show, from the script and datablocks handed to gnuplot (kept by a stand-in on PATH that
# runs the real gnuplot) and from the rendered SVG or PNG; and that a failed or interrupted
# write leaves no file.
file(GLOB TMBS_PICTURE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tmbs_add_test(pictures_test SOURCES ${TMBS_PICTURE_TESTS} LIBRARIES tmbs::io)
