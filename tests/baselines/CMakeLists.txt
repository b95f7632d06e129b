# Baseline solver and planner tests.
