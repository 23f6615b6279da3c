# The ablation's Ipopt row with Ipopt's own iteration cap (3000 per frame) instead of a 2 Hz
# planner's 50, no latency (its compute time does not delay its commands): whether the
# conventional formulation *can* find safe plans here when time is free, as opposed to whether
# it finds them in time. Paired with SaferPath on ablation.yaml's trials (it extends that file:
# the same seeds, scene, robot and mission).
extends: ablation.yaml
name: ablation_uncapped
description: "Ablation on the narrow corridors: the Ipopt row without a per-frame budget (Ipopt's 3000 iterations), latency none."
methods:
  guidance_mpc: null
  wo_tsm: null
  wo_em: null
  wo_mp_sves_slsqp: null
  wo_mp_sves: {label: "w/o MP-SVES (Ipopt, 3000 iterations)", pipeline: {refiner: {max_solve_time: 1000, max_iterations: 3000}}}
