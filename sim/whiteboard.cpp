#include "sim/whiteboard.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sim {

Eigen::Vector2d BoardView::Pixel(const Eigen::Vector3d& p) const {
  const double half = 0.5 * size_m;
  return {(p.x() - (center.x() - half)) * pixels_per_m, ((center.y() + half) - p.y()) * pixels_per_m};
}

Image DrawWhiteboard(const BoardView& view, const Eigen::Vector3d& c, double radius,
                     const std::vector<InkLayer>& layers) {
  const int size = static_cast<int>(std::lround(view.size_m * view.pixels_per_m));
  Image image(size, size, {250, 250, 250});

  // the desired circle, thin
  const int segments = 720;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * M_PI * i / segments, a1 = 2 * M_PI * (i + 1) / segments;
    const Eigen::Vector2d p0 = view.Pixel(c + radius * Eigen::Vector3d(std::cos(a0), std::sin(a0), 0));
    const Eigen::Vector2d p1 = view.Pixel(c + radius * Eigen::Vector3d(std::cos(a1), std::sin(a1), 0));
    image.Line(p0.x(), p0.y(), p1.x(), p1.y(), 1.0, {160, 160, 160});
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

InkTrail InkFromTimeseries(const std::string& path, double board_z) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string name; std::getline(hs, name, ',');) names.push_back(name);
  int ix = -1, iy = -1, iz = -1;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "p_true_x") ix = static_cast<int>(i);
    if (names[i] == "p_true_y") iy = static_cast<int>(i);
    if (names[i] == "p_true_z") iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) throw std::runtime_error(path + ": no p_true_x/y/z columns");
  InkTrail ink(board_z);
  std::vector<double> row(names.size());
  for (std::string line; std::getline(in, line);) {
    std::stringstream ls(line);
    std::string cell;
    for (size_t i = 0; i < names.size() && std::getline(ls, cell, ','); ++i) row[i] = std::strtod(cell.c_str(), nullptr);
    ink.Add(Eigen::Vector3d(row[ix], row[iy], row[iz]));
  }
  return ink;
}

}  // namespace sim
