"""Study jobs: what a case does (a run, a back-end benchmark, a projector benchmark)."""
