#pragma once
// Particles from a scene's bodies: lattice points inside each shape, jitter, mass, velocity.
#include <vector>

#include "io/scene.hpp"

namespace rheo {

struct Generated {
  Particles particles;
  std::vector<double> density;  // initial density per particle (rest or hydrostatic)
  std::vector<double> energy;   // initial specific energy (from the body's temperature)
  std::vector<std::uint8_t> hold_temperature;
  std::vector<int> body;        // body index per particle (ids are generation order)
};

Generated generate_particles(const Scene& scene);

// The number of lattice sites that set-up visits for a body (those in its bounding box, a
// bound on its particle count), in floating point so that no lattice overflows it. The scene
// reader refuses a body whose count does not fit in memory before anything is allocated.
double lattice_sites(const BodySpec& body, int dim);

// A body's lattice points inside its shape, before jitter, without those that a periodic axis
// would put on top of their own image; `in_shape` receives the count before that filter. The
// scene reader uses them to refuse empty and overlapping bodies.
std::vector<Vec> body_points(const BodySpec& body, const Domain& domain,
                             std::size_t* in_shape = nullptr);

}  // namespace rheo
