// Whiteboard drawings (the paper's Fig. 11): a top-down image of the board with the ink the pen
// left, in each case's colour, over the desired circle drawn thin.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "sim/image.h"
#include "sim/renderer.h"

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

// The drawing: the desired circle thin in grey, then each layer's ink.
Image DrawWhiteboard(const BoardView& view, const Eigen::Vector3d& circle_center, double radius,
                     const std::vector<InkLayer>& layers);

// The ink of a run from its time series (timeseries.csv: p_true_x/y/z), with the board at z.
InkTrail InkFromTimeseries(const std::string& csv_path, double board_z);

}  // namespace sim
