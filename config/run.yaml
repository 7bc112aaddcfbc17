# Run settings that are not part of a scenario (`mexi run --config FILE`); defaults shown.
tick_rate_hz: 25        # perception, behaviour and emotion run at the paper's frame rate
pwm_frame_s: 0.02       # 50 Hz servo frames; physics (2 ms steps) in between
video_camera: three_quarter   # model camera that films the head: front | three_quarter
render:
  eye_width_px: 320
  eye_height_px: 240
  view_width_px: 640    # outside camera, for videos
  view_height_px: 480
  shadows: false        # 2.3x slower in software rendering
  reflections: false
  multisamples: 0       # MSAA: 1.8x slower; the eyes do not need it
  # Not settable here (RenderSettings in src/sim/renderer.h, docs/performance.md), but for a
  # measurement with `mexi bench --render KEY=VALUE`: frustum_culling (true), plane_grid_m
  # (0.5), plane_textures_trilinear (false), eye_geom_slices (14), eye_geom_stacks (8).
