# Dynamics: the state derivative, hold, inverse dynamics, sampled motion, the oil column's
# modes and the integrators, and `tmbs simulate`, `tmbs hold` and `tmbs trajectory` through
# the executable (round trips, the power balance, limits, summaries, plots).
tmbs_add_subject_tests()
