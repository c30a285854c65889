#pragma once
// Localize's first, coarse step: where the cube lies on a table, from one image of a calibrated
// camera that sees the whole table (the cell's global camera, the cube some 30 pixels across:
// too small for sticker grids). The table top is one colour; the cube is whatever on it is not,
// a blob of a cube's size in the image. Its centroid's ray meets the plane of the cube's centre
// (the table top plus half an edge) at the cube's position, to about a centimetre; its rotation
// is left to the close view (the eye-in-hand camera) that follows.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::vision {

// The table as the cell knows it: the middle of its top, its half extents along world x and y.
struct TableTop {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector2d half_extents_m = Eigen::Vector2d::Zero();
};

struct TableFinderOptions {
  double cube_size_m = 0.057;
  // A pixel is not the table when its colour, the image smoothed by a Gaussian of this sigma, is
  // this far (Euclidean, 8-bit BGR) from the table's (the median over its image region). On a tan
  // table a white face in shade under half the light came within 27 of it.
  double blur_sigma_px = 1.0;
  double colour_distance = 20.0;
  // Blobs of a cube's expected area (its silhouette: about 1.3 face areas at this camera's slant)
  // within these factors are candidates.
  double min_area_factor = 0.35, max_area_factor = 3.0;
  double max_aspect = 2.5;  // of a candidate's bounding box
  double margin_m = 0.01;   // the table's rim kept out of the search
};

struct TableFinding {
  bool found = false;
  std::string failure;  // "no cube on the table", "2 cube-sized blobs on the table", ...
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the cube's centre (world)
  double area_px = 0.0, expected_area_px = 0.0;
  int candidates = 0;
};

TableFinding find_cube_on_table(const cv::Mat& bgr, const effector::CameraInfo& camera,
                                const TableTop& table, const TableFinderOptions& options = {});

}  // namespace bimanip::vision
