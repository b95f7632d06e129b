# UT-mu2 from its URDF: the robot of robot.yaml (every setting), with the model read from
# ut-mu2.urdf (made by `pedilab-ztk2mjcf --urdf` from magnum.ztk) instead of ut-mu2.xml.
# pedilab converts the URDF to MJCF in memory: a free joint on the trunk, a level floor, the soles
# of robot.yaml and a torque motor per joint limited by its <limit effort> (see docs/robots.md, "URDF").
extends: robot.yaml
model: ut-mu2.urdf
