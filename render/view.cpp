#include "view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace granudamp {

namespace {

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f ortho(float halfWidth, float halfHeight, float nearPlane, float farPlane) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 1.0f / halfWidth;
  m(1, 1) = 1.0f / halfHeight;
  m(2, 2) = -2.0f / (farPlane - nearPlane);
  m(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  return m;
}

Eigen::Matrix4f perspective(float fovY, float aspect, float nearPlane, float farPlane) {
  const float t = 1.0f / std::tan(0.5f * fovY);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  m(2, 3) = 2.0f * farPlane * nearPlane / (nearPlane - farPlane);
  m(3, 2) = -1.0f;
  return m;
}

}  // namespace

Camera frameCavity(ViewChoice kind, const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                   double aspect, double margin) {
  const Eigen::Vector3f centre = (0.5 * (low + high)).cast<float>();
  const Eigen::Vector3f size = (high - low).cast<float>();
  const float lengthX = size.x(), height = size.y(), width = size.z();
  const float a = static_cast<float>(aspect), m = static_cast<float>(margin);
  Camera c;
  const float depth = 4.0f * size.sum();
  switch (kind) {
    case ViewChoice::Side: {  // looking along -z: x to the right, y up
      c.view = lookAt(centre + Eigen::Vector3f(0, 0, depth / 2), centre, Eigen::Vector3f::UnitY());
      const float halfH = 0.5f * m * std::max(height, lengthX / a);
      c.projection = ortho(halfH * a, halfH, 0.01f * depth, depth);
      break;
    }
    case ViewChoice::Top: {  // looking down -y: x to the right, z towards the bottom
      c.view = lookAt(centre + Eigen::Vector3f(0, depth / 2, 0), centre, -Eigen::Vector3f::UnitZ());
      const float halfH = 0.5f * m * std::max(width, lengthX / a);
      c.projection = ortho(halfH * a, halfH, 0.01f * depth, depth);
      break;
    }
    case ViewChoice::Perspective: {
      c.orthographic = false;
      const float radius = 0.5f * size.norm();
      const float fov = 0.6f;  // rad, vertical
      const float fit = radius / std::sin(0.5f * std::min(fov, fov * a)) * 1.05f;
      const Eigen::Vector3f direction = Eigen::Vector3f(0.55f, 0.6f, 1.0f).normalized();
      c.view = lookAt(centre + fit * direction, centre, Eigen::Vector3f::UnitY());
      c.projection = perspective(fov, a, 0.2f * fit, 3.0f * fit);
      break;
    }
  }
  return c;
}

double filledAspect(ViewChoice kind, const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
  const Eigen::Vector3d size = high - low;
  switch (kind) {
    case ViewChoice::Side:
      return size.x() / size.y();
    case ViewChoice::Top:
      return size.x() / size.z();
    case ViewChoice::Perspective:
      break;
  }
  return 1.6;  // the three-quarter view fits the box's bounding sphere: any aspect serves
}

Eigen::Vector2f projectToPixel(const Camera& camera, const Eigen::Vector3f& point, int width,
                               int height) {
  const Eigen::Vector4f clip = camera.projection * camera.view * point.homogeneous();
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {0.5f * (x + 1.0f) * static_cast<float>(width),
          0.5f * (1.0f - y) * static_cast<float>(height)};
}

}  // namespace granudamp
