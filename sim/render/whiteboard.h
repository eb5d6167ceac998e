// Whiteboard drawings (the paper's Fig. 11): a top-down image of the board with the ink the pen
// left, in each case's colour, over the desired path drawn thin.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/ink.h"

namespace sim {

struct BoardView {
  Eigen::Vector2d center{0.61, 0.10};  // m, W: the image's centre
  double size_m = 0.30;                // the square of board shown
  double pixels_per_m = 2000.0;        // 0.5 mm a pixel
  double ink_width_m = 0.0015;         // a marker's line

  Eigen::Vector2d Pixel(const Eigen::Vector3d& p_W) const;  // column, row from the top
};

struct InkLayer {
  const InkTrail* ink;
  Rgb colour;
};

// The drawing: the desired path (a polyline) thin in grey, then each layer's ink.
Image DrawWhiteboard(const BoardView& view, const std::vector<Eigen::Vector3d>& desired,
                     const std::vector<InkLayer>& layers);

// The desired path from a trace's rows of p_desired (size x 3), a point every 0.5 mm.
std::vector<Eigen::Vector3d> DesiredPath(const Eigen::MatrixXd& p_desired);

// What a run's time series holds for a drawing: the ink (p_true, the board at z) and the desired
// path (p_desired), each size x 3 (sim/experiment/trace.h reads them from a run's files).
struct DrawnRun {
  InkTrail ink;
  std::vector<Eigen::Vector3d> desired;
};
DrawnRun MakeDrawnRun(const Eigen::MatrixXd& p_true, const Eigen::MatrixXd& p_desired,
                      double board_z);

// The cases side by side (the report's Fig. 11), `columns` panels a row: each case's own board
// (its ink in its colour over the desired path), its name drawn in its top-left corner in
// strokes (I, V, X), so that no case hides another.
struct CasePanel {
  std::string case_name;
  const DrawnRun* run;
};
Image DrawCaseGrid(const BoardView& view, const std::vector<CasePanel>& panels, int columns = 3);

}  // namespace sim
