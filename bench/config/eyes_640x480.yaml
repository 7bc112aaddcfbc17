# mexi bench --config: the eyes at 640x480 (scaling table of docs/performance.md);
# everything else as config/run.yaml
render:
  eye_width_px: 640
  eye_height_px: 480
