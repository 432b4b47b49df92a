# Forward kinematics: lengths to a pose by the faithful and the fast solvers and the batched
# path, the faithful path's pinned values, and the row policy of `tmbs pose` (length checks,
# convergence, warm starts, branches, rows near singular poses).
tmbs_add_subject_tests()
