# the rig's parts on their own: the run's voice and the behaviours that speak
mexi_add_test(rig_test
  SOURCES speech_director_test.cc
  DEPS mexi_rig
  LABELS speech)
