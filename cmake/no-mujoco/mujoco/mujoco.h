// Found before the system's MuJoCo in a build without the robot layer (cmake/Warnings.cmake): a
// file outside the robot layer that includes MuJoCo fails to compile instead of quietly needing it.
#error "MuJoCo included in a build with PEDILAB_WITH_MUJOCO=OFF: only the robot layer may include it"
