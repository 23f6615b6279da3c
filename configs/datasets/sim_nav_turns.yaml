# sim_nav.yaml with turns away from the route as well (docs/models.md, "Training data"): about
# every 20 s of driving the expert's waypoints are rotated about the robot by 90-180 degrees for
# 2.5 s, so the robot turns away from the route (as after an emergency rotation), then the
# expert turns it back: the data show states facing away from the route and the way back.
#   build/bin/saferpath dataset generate configs/datasets/sim_nav_turns.yaml --out data/sim_nav_turns
extends: sim_nav.yaml
name: sim_nav_turns
description: "sim_nav with turns away from the route (90-180 degrees) and the recovery; zig-zag corridors held out."
expert:
  pipeline:
    guidance: {spin_rate: 0.05, spin_duration: 2.5, spin_angle: 3.14159}
