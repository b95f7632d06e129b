# render: the render options of `pedilab plan` and `pedilab drive` (reports/render draws).
target_sources(pedilab_experiments PRIVATE render_request.cpp)
target_link_libraries(pedilab_experiments PUBLIC pedilab_render)
