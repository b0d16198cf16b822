cfddem_module(cfddem_simulation SOURCES initial_bed.cpp probe_recorder.cpp simulation.cpp tracked_particle_probe.cpp
  DEPS cfddem_scene cfddem_coupling cfddem_probes cfddem_io)
