# the loop through fake seams, the tick record's signals (no files, no GL, no firmware), and the
# wall clock's pacing
mexi_add_test(loop_test
  SOURCES loop_test.cc wall_clock_pacer_test.cc
  DEPS mexi_rig)
