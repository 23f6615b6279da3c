"""Export-safe PyTorch re-creations of GNM, ViNT, NoMaD and Depth-Anything-V2 for OpenCV 4.6 DNN.

Every network here has the parameter names of its upstream implementation (so an upstream
state_dict loads with strict checking) and is parameterised by width, so the same code builds the
full-size networks and the "xtiny" test fixtures. Each block that OpenCV 4.6 cannot import or
computes wrongly is written in an equivalent export-safe form (see docs in ``rewrites.py``); the
upstream formulation stays available as a reference path (``rewrites.reference_mode``) so that
every rewrite can be checked in PyTorch.
"""
