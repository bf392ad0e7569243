#pragma once
// Cameras framing the cavity: the paper's views (top: the horizontal x-z plane; side: x-y)
// and a perspective three-quarter view. Framing follows the cavity and its motion range.
#include <Eigen/Core>
#include <string>

namespace granudamp {

enum class ViewKind { Top, Side, Perspective };

struct Camera {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  bool orthographic = true;
};

// Box [xMin, xMax] x [0, H] x [0, W] in the lab frame must fit in an image of the aspect.
Camera frameCavity(ViewKind kind, double xMin, double xMax, double height, double width,
                   double aspect);

ViewKind parseViewKind(const std::string& name);  // "top", "side", "perspective"
const char* viewKindName(ViewKind kind);

}  // namespace granudamp
