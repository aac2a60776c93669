"""Layer 4: operating dragval: nightly runs against baselines.
"""
