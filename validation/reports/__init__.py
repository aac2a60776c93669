"""Layer 4: paper tables and figures built on runs and planners (matplotlib, LaTeX, files).
"""
