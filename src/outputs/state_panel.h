#pragma once
// What the video and the live viewer show beside the head, from the tick record: the eyes with
// perception's findings drawn on, and the state panel (emotions, drives, the behaviours' gains
// and influences). One reading of the record for both, so the two views cannot disagree.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "loop/tick_record.h"

namespace mexi {

struct StatePanel {
  struct Level {
    std::string name;
    double value = 0.0;
  };
  struct Behaviour {
    std::string name;
    double gain = 0.0, influence = 0.0;
  };
  double t_s = 0.0;
  std::vector<Level> emotions;  // 0..1
  std::vector<Level> drives;    // -1..1
  std::vector<Behaviour> behaviours;
};

/// The panel of a record, its rows found by the signal names ("emotion.<name>",
/// "drive.<name>", "behavior.<Name>.gain|influence").
void ReadStatePanel(const TickSignals& signals, const TickRecord& record, StatePanel* panel);

/// The video's panel under the composed frame: bars, 150 px high, `width` wide.
void DrawStatePanel(const StatePanel& panel, int width, cv::Mat* out);
/// The viewer's text panel: the time, every emotion and drive, and the behaviours that shape
/// the face now (influence above 0.05).
std::vector<std::string> StatePanelLines(const StatePanel& panel);

/// Copies the record's eye images into `left` and `right` (the renderer's buffers are reused
/// next tick) and, with `overlays`, draws perception's findings on them.
void CopyEyesWithOverlay(const TickRecord& record, bool overlays, cv::Mat* left, cv::Mat* right);

}  // namespace mexi
