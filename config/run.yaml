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
  # what makes the eyes cheap in software rendering and keeps perception working (the fields
  # of RenderSettings in src/sim/renderer.h; figures in docs/performance.md)
  frustum_culling: true # geoms outside an eye's view are not drawn (same pixels)
  plane_grid_m: 0.5     # the floor's grid spacing at least this, m (0: the model's)
  plane_textures_trilinear: false  # the floor's checker sampled bilinearly from one mipmap level
  eye_geom_slices: 14   # round geoms in the eyes: 14 x 8 (0: the model's 28 x 16; the
  eye_geom_stacks: 8    # outside view keeps the model's)
parallel_eyes: true     # the two eyes' perception on two threads: the same percepts, sooner
gl: osmesa              # the eyes' GL: osmesa (software) | egl (a GPU device, else surfaceless Mesa; bench/gpu.sh)
