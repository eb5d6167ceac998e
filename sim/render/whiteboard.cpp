#include "sim/render/whiteboard.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sim {

Eigen::Vector2d BoardView::Pixel(const Eigen::Vector3d& p) const {
  const double half = 0.5 * size_m;
  return {(p.x() - (center.x() - half)) * pixels_per_m,
          ((center.y() + half) - p.y()) * pixels_per_m};
}

Image DrawWhiteboard(const BoardView& view, const std::vector<Eigen::Vector3d>& desired,
                     const std::vector<InkLayer>& layers) {
  const int size = static_cast<int>(std::lround(view.size_m * view.pixels_per_m));
  Image image(size, size, {250, 250, 250});

  // the desired path, thin
  for (size_t i = 0; i + 1 < desired.size(); ++i) {
    const Eigen::Vector2d a = view.Pixel(desired[i]), b = view.Pixel(desired[i + 1]);
    image.Line(a.x(), a.y(), b.x(), b.y(), 1.0, {160, 160, 160});
  }

  // the ink, stroke by stroke
  const double width = view.ink_width_m * view.pixels_per_m;
  for (const InkLayer& layer : layers) {
    for (const auto& stroke : layer.ink->strokes()) {
      for (size_t i = 0; i < stroke.size(); ++i) {
        const Eigen::Vector2d a = view.Pixel(stroke[i]);
        const Eigen::Vector2d b = view.Pixel(stroke[i + 1 < stroke.size() ? i + 1 : i]);
        image.Line(a.x(), a.y(), b.x(), b.y(), width, layer.colour, 0.85);
      }
    }
  }
  return image;
}

std::vector<Eigen::Vector3d> DesiredPath(const Eigen::MatrixXd& p_desired) {
  std::vector<Eigen::Vector3d> path;
  for (Eigen::Index k = 0; k < p_desired.rows(); ++k) {
    const Eigen::Vector3d p = p_desired.row(k).transpose();
    if (path.empty() || (p - path.back()).norm() >= 0.0005 || k + 1 == p_desired.rows())
      path.push_back(p);
  }
  return path;
}

namespace {

// a Roman numeral of I, V and X in strokes, its top-left corner at (x, y), `h` pixels high
void DrawNumeral(Image& image, double x, double y, double h, const std::string& text, Rgb c) {
  const double w = 0.6 * h, gap = 0.3 * h, line = std::max(2.0, 0.12 * h);
  for (char ch : text) {
    if (ch == 'I') {
      image.Line(x + 0.1 * h, y, x + 0.1 * h, y + h, line, c);
      x += 0.2 * h + gap;
    } else if (ch == 'V') {
      image.Line(x, y, x + 0.5 * w, y + h, line, c);
      image.Line(x + 0.5 * w, y + h, x + w, y, line, c);
      x += w + gap;
    } else if (ch == 'X') {
      image.Line(x, y, x + w, y + h, line, c);
      image.Line(x + w, y, x, y + h, line, c);
      x += w + gap;
    } else {
      x += w + gap;  // another letter: a space (the drawing stays, unnamed)
    }
  }
}

}  // namespace

Image DrawCaseGrid(const BoardView& view, const std::vector<CasePanel>& panels, int columns) {
  const int size = static_cast<int>(std::lround(view.size_m * view.pixels_per_m));
  const int gutter = 6;
  const int count = static_cast<int>(panels.size());
  const int cols = std::max(1, std::min(columns, count));
  const int rows = std::max(1, (count + cols - 1) / cols);
  Image grid(cols * size + (cols - 1) * gutter, rows * size + (rows - 1) * gutter, {120, 120, 120});
  for (int i = 0; i < count; ++i) {
    const CasePanel& p = panels[i];
    const Image panel =
        DrawWhiteboard(view, p.run->desired, {{&p.run->ink, InkColour(p.case_name)}});
    const int x0 = (i % cols) * (size + gutter), y0 = (i / cols) * (size + gutter);
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) grid.set(x0 + x, y0 + y, panel.at(x, y));
    }
    DrawNumeral(grid, x0 + 20, y0 + 20, 40, p.case_name, InkColour(p.case_name));
  }
  return grid;
}

DrawnRun MakeDrawnRun(const Eigen::MatrixXd& p_true, const Eigen::MatrixXd& p_desired,
                      double board_z) {
  DrawnRun run{InkTrail(board_z), {}};
  for (Eigen::Index k = 0; k < p_true.rows(); ++k) run.ink.Add(p_true.row(k).transpose());
  run.desired = DesiredPath(p_desired);
  return run;
}

}  // namespace sim
