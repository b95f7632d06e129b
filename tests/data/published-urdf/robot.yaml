# The test robot "UT-mu2 as published" (make_published_urdf.py): the shipped robot's settings with
# its URDF as a ROS description carries it. Its package:// meshes resolve with
# `--package-path tests/data/published-urdf/packages` (or PEDILAB_PACKAGE_PATH).
extends: ../../../models/ut-mu2/robot.yaml
model: ut-mu2-published.urdf
