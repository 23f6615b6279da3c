# Control row: the guidance tracked by SaferPath's own MPC tracker (the same plugin, horizon,
# step and robot limits as methods/saferpath.yaml), with no mapper, no refiner and no
# supervisor. Against the baseline (guidance + PD) it shows what the tracker alone changes;
# against SaferPath, what the safety layer adds on the same tracker.
extends: saferpath.yaml
pipeline:
  mapper: none
  refiner: passthrough
  supervisor: passthrough
