"""Layer 1: what a user may write (the scenario schema, schedules, errors, times, constants).
"""
