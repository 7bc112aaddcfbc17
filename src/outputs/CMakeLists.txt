# what a run leaves behind, made from the tick records: the trace, the video, the plot, the
# state panel, the live view, and the output folder they are written into
mexi_add_library(mexi_outputs
  SOURCES image_file.cc kill_point.cc live_view.cc output_folder.cc plot.cc run_video.cc state_panel.cc trace.cc
          trace_recorder.cc video_recorder.cc
  DEPS mexi_loop mexi_viewer opencv_videoio)
