# Whole-body tests (robot model, IK, inverse dynamics).
