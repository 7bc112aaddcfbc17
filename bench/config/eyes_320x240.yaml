# mexi bench --config: the eyes at 320x240 (scaling table of docs/performance.md);
# everything else as config/run.yaml
render:
  eye_width_px: 320
  eye_height_px: 240
