# mexi bench --config: the eyes at 160x120 (scaling table of docs/performance.md);
# everything else as config/run.yaml
render:
  eye_width_px: 160
  eye_height_px: 120
