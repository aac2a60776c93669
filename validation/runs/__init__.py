"""Layer 3: a run from scenario to run folder (replay, pipeline, metrics, the run-folder contract).
"""
