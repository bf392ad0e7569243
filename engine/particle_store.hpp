#pragma once
// Particles as a structure of arrays, sized once at load (a damper never gains particles).
#include <vector>

#include "types.hpp"

namespace granudamp {

struct ParticleStore {
  Matrix3X position;         // m, lab frame
  Matrix3X velocity;         // m/s; full step between steps, half step inside one
  Matrix3X angularVelocity;  // rad/s
  Matrix3X force;            // N, total including gravity, from the last force evaluation
  Matrix3X torque;           // N m
  Eigen::Matrix4Xd orientation;  // unit quaternion (w, x, y, z), body to lab; for output only
  Eigen::VectorXd radius;      // m
  Eigen::VectorXd mass;        // kg
  Eigen::VectorXd invMass;     // 1/kg
  Eigen::VectorXd invInertia;  // 1/(kg m^2), solid sphere I = 2/5 m r^2
  std::vector<int> species;    // index into Scene::species
  std::vector<int> id;         // stable identity (placement order), survives reordering

  int size() const { return static_cast<int>(radius.size()); }

  void resize(int n) {
    position.setZero(3, n);
    velocity.setZero(3, n);
    angularVelocity.setZero(3, n);
    force.setZero(3, n);
    torque.setZero(3, n);
    orientation.setZero(4, n);
    orientation.row(0).setOnes();
    radius.setZero(n);
    mass.setZero(n);
    invMass.setZero(n);
    invInertia.setZero(n);
    species.assign(n, 0);
    id.assign(n, 0);
  }
};

}  // namespace granudamp
