# The ablation of ablation.yaml with every row under the measured-latency model: a frame's
# compute time delays the commands planned from it, as on hardware, and solver time limits bind
# (the Ipopt row gets a 2 Hz planner's budget, 0.25 s CPU and 50 iterations per solve). Results
# then depend on the machine's speed and load.
extends: ablation.yaml
name: ablation_measured
description: "Ablation on the narrow corridors, every row with measured latency."
methods:
  saferpath: {latency: {model: measured}}
  guidance_mpc: {latency: {model: measured}}
  wo_tsm: {latency: {model: measured}}
  wo_mp_sves: {latency: {model: measured}}
  wo_mp_sves_slsqp: {latency: {model: measured}}
  wo_em: {latency: {model: measured}}
