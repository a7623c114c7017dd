"""The granular model's room: rigid discs (2D) or rods (1D) with Maury's contact scheme.

``model`` is the plugin (model ``granular``); the private modules are its parts (contacts and their
right-hand sides, the contact solvers pgs and ipm with their numba kernels, the coarse-graining onto
the grid); ``grain_groups`` places the grains of a group (box, disc, points) and is public, since the
granular benchmark places its packings with it.
"""
