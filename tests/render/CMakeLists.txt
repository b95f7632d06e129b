# Rendering tests: one frame of UT-mu2 (size, the robot against the empty floor, its image moving
# with the base, floor markers), snapshot strips, drive videos, the CLI's render options and the
# error without GL. Skipped in the sanitizer build (render_support.hpp says why).
pedilab_test(render_tests LAYER pedilab_render
  frame_test.cpp
  render_cli_test.cpp
  report_strips_test.cpp
  strip_test.cpp
)
if(PEDILAB_SANITIZE)
  target_compile_definitions(render_tests PRIVATE PEDILAB_SANITIZED_BUILD)
endif()
