#pragma once
// Cameras framing the cavity: the paper's views (top: the horizontal x-z plane; side: x-y)
// and a perspective three-quarter view. Framing follows the cavity and its motion range.
#include <Eigen/Core>

#include "output_settings.hpp"

namespace granudamp {

struct Camera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  bool orthographic = true;
};

// The lab-frame box [low, high] must fit in an image of the aspect, with `margin` times its
// size around it in the orthographic views (1.3 leaves room above for a frame's text lines).
Camera frameCavity(ViewChoice kind, const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                   double aspect, double margin);

// Width over height of the image that the box [low, high] fills in the view: what a contact
// sheet's tile is cut to.
double filledAspect(ViewChoice kind, const Eigen::Vector3d& low, const Eigen::Vector3d& high);

// Pixel (x right, y down, pixel centres at +0.5) where a lab-frame point lands.
Eigen::Vector2f projectToPixel(const Camera& camera, const Eigen::Vector3f& point, int width,
                               int height);

}  // namespace granudamp
