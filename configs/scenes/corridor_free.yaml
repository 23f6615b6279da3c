# The corridor of scenes A and B with no unseen obstacles: does a learned model alone really
# navigate (docs/results.md, "Learned guidance")?
extends: example_corridor.yaml
name: corridor_free
randomisers: null
