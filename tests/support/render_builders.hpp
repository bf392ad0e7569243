#pragma once
// Frames for the render tests and benchmark: particles as plain arrays in the Table-1 cavity.
#include <vector>

#include "frame_renderer.hpp"
#include "placement.hpp"
#include "scene_builders.hpp"

namespace granudamp::testing {

struct Spheres {
  std::vector<float> positions, radii, colours;
  std::vector<float> orientations;  // empty: no rotation marks
  FrameScene scene() const {
    FrameScene s;
    s.count = static_cast<int>(radii.size());
    s.positions = positions.data();
    s.radii = radii.data();
    s.colours = colours.data();
    s.orientations = orientations.empty() ? nullptr : orientations.data();
    s.length = 0.058;
    s.height = 0.038;
    s.width = 0.038;
    return s;
  }
};

// `count` Table-1 particles on the placement lattice, coloured along the colour map by index.
inline Spheres placedBed(int count, bool withOrientations) {
  Scene scene;
  scene.species = {Species{0.003, acrylic(), count}};
  const ParticleStore particles = placeParticles(scene);
  Spheres spheres;
  for (int i = 0; i < particles.size(); ++i) {
    for (int a = 0; a < 3; ++a) spheres.positions.push_back(static_cast<float>(particles.position(a, i)));
    spheres.radii.push_back(static_cast<float>(particles.radius[i]));
    const auto c = colourMap(static_cast<float>(i) / static_cast<float>(count));
    spheres.colours.insert(spheres.colours.end(), c.begin(), c.end());
    if (withOrientations) spheres.orientations.insert(spheres.orientations.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  return spheres;
}

}  // namespace granudamp::testing
