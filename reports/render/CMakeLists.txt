# pedilab_render: MuJoCo's renderer off screen (EGL, software GL without a GPU): frames of the
# robot, snapshot strips (cf. the paper's Fig. 8) and drive videos (ffmpeg, or animated PNG).
add_library(pedilab_render
  drive_video.cpp
  offscreen_context.cpp
  png_file.cpp
  posture_series.cpp
  render_model.cpp
  rgb_image.cpp
  robot_renderer.cpp
  snapshot_strip.cpp
  video_sink.cpp
)
target_link_libraries(pedilab_render PUBLIC pedilab_robot PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS} pedilab_options)
# EGL's headers only: libEGL is opened at run time, when something is rendered (offscreen_context.cpp).
target_include_directories(pedilab_render PRIVATE ${OPENGL_EGL_INCLUDE_DIRS})
