# Robot descriptions (MJCF, URDF) and their per-robot settings, and the ZTK -> MJCF / URDF converter
# that makes them from the committed source model (so no number is hand-copied).
add_library(pedilab_ztk STATIC
  tools/chain_text.cpp
  tools/mjcf_writer.cpp
  tools/urdf_writer.cpp
  tools/ztk_parser.cpp
)
target_include_directories(pedilab_ztk PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pedilab_ztk PUBLIC Eigen3::Eigen fmt::fmt PRIVATE pedilab_options)

add_executable(pedilab-ztk2mjcf tools/ztk2mjcf.cpp)
target_link_libraries(pedilab-ztk2mjcf PRIVATE pedilab_ztk pedilab_options)

# The committed models and the converter arguments that make each one. The regeneration test
# (tests/whole_body) runs the same arguments and compares byte for byte.
set(PEDILAB_UT_MU2_DIR ${CMAKE_CURRENT_SOURCE_DIR}/ut-mu2)
set(PEDILAB_UT_MU2_CONVERTER_ARGS
  ${PEDILAB_UT_MU2_DIR}/magnum.ztk --model-name ut-mu2 --rated-torque 4.8
  --licence ${PEDILAB_UT_MU2_DIR}/LICENSE
  CACHE INTERNAL "pedilab-ztk2mjcf arguments for models/ut-mu2/ut-mu2.xml")
set(PEDILAB_UT_MU2_MJCF ${PEDILAB_UT_MU2_DIR}/ut-mu2.xml CACHE INTERNAL "committed UT-mu2 MJCF")
set(PEDILAB_UT_MU2_URDF ${PEDILAB_UT_MU2_DIR}/ut-mu2.urdf CACHE INTERNAL "committed UT-mu2 URDF")

# `cmake --build <build> --target regenerate-models` rewrites the committed MJCF and URDF in the
# source tree.
add_custom_target(regenerate-models
  COMMAND pedilab-ztk2mjcf ${PEDILAB_UT_MU2_CONVERTER_ARGS} --output ${PEDILAB_UT_MU2_MJCF}
  COMMAND pedilab-ztk2mjcf ${PEDILAB_UT_MU2_CONVERTER_ARGS} --urdf --output ${PEDILAB_UT_MU2_URDF}
  DEPENDS pedilab-ztk2mjcf
  COMMENT "Regenerating models/ut-mu2/ut-mu2.xml and ut-mu2.urdf from magnum.ztk"
  VERBATIM)

# MuJoCo's humanoid as a URDF (models/mujoco-humanoid/humanoid.urdf), made from its MJCF through
# MuJoCo: the URDF route's test robot that is not UT-mu2.
set(PEDILAB_HUMANOID_DIR ${CMAKE_CURRENT_SOURCE_DIR}/mujoco-humanoid)
set(PEDILAB_HUMANOID_MJCF ${PEDILAB_HUMANOID_DIR}/humanoid.xml CACHE INTERNAL "committed humanoid MJCF")
set(PEDILAB_HUMANOID_URDF ${PEDILAB_HUMANOID_DIR}/humanoid.urdf CACHE INTERNAL "committed humanoid URDF")
if(PEDILAB_WITH_MUJOCO)
  add_executable(pedilab-mjcf2urdf tools/mjcf2urdf.cpp)
  target_link_libraries(pedilab-mjcf2urdf PRIVATE mujoco::mujoco Eigen3::Eigen fmt::fmt pedilab_options)
  add_custom_command(TARGET regenerate-models POST_BUILD
    COMMAND pedilab-mjcf2urdf ${PEDILAB_HUMANOID_MJCF} --output ${PEDILAB_HUMANOID_URDF}
    COMMENT "Regenerating models/mujoco-humanoid/humanoid.urdf from humanoid.xml"
    VERBATIM)
  add_dependencies(regenerate-models pedilab-mjcf2urdf)
endif()

# Installed beside the executable's share folder, where an installed pedilab looks for its default
# robot (<prefix>/share/pedilab/models/ut-mu2/robot.yaml).
install(FILES ut-mu2/robot.yaml ut-mu2/ut-mu2.xml ut-mu2/robot-urdf.yaml ut-mu2/ut-mu2.urdf
  ut-mu2/LICENSE ut-mu2/NOTICE ut-mu2/README.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pedilab/models/ut-mu2)
install(FILES mujoco-humanoid/robot.yaml mujoco-humanoid/humanoid.xml mujoco-humanoid/robot-urdf.yaml
  mujoco-humanoid/humanoid.urdf mujoco-humanoid/LICENSE mujoco-humanoid/README.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pedilab/models/mujoco-humanoid)
