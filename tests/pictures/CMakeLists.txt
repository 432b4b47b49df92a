# Picture tests: GoogleTest cases that run the built tmbs's plots and check what each picture
# must show, from the script and datablocks handed to gnuplot (kept by a stand-in on PATH that
# runs the real gnuplot) and from the rendered SVG or PNG; that a failed or interrupted write
# leaves no file; gnuplot's messages; and the tick labels of the plots' y axes.
tmbs_add_subject_tests(SLOW picture_write_test)
