# The baseline of the paper's tables: the guidance executed directly by the upstream PD
# controller, with no perception and no safety layer.
pipeline:
  mapper: none
  refiner: passthrough
  supervisor: passthrough
  tracker: pd
