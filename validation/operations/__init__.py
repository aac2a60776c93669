"""Closed-loop operations: navigation, density estimation and the replanning loop on the truth."""
