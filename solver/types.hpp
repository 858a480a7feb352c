#pragma once
// Basic numeric types shared by every part of the solver.
//
// Positions and vectors are always 3-component; in 2D the z component stays exactly zero, so
// one code path serves both dimensions (the kernels and RK bases take the dimension explicitly).
#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rheo {

using Vec = Eigen::Vector3d;
using Mat = Eigen::Matrix3d;  // velocity gradient: grad_v(a, b) = d v_a / d x_b

enum class Phase : std::uint8_t { fluid = 0, solid = 1 };

// Free-surface class of a particle (MODEL.md section 7).
enum class SurfaceClass : std::uint8_t { bulk = 0, layer = 1, surface = 2, splash = 3 };

// How a particle moves: integrated by the forces, held fixed, or moved at its own (constant)
// velocity regardless of forces (a driven wall); `anchored`: held fixed while solid, made free by
// `phase_change` when it melts (a solid attached to its container).
enum class Motion : std::uint8_t { free = 0, fixed = 1, prescribed = 2, anchored = 3 };

// Whether a particle of this motion is material that can change phase (walls never do).
inline bool changes_phase(Motion m) { return m == Motion::free || m == Motion::anchored; }

// A user's mistake in a scene: reported with exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An input problem found in one particle's data during the run (a particle that would need
// more bonds than a list holds): on several ranks only the rank that holds the particle sees it.
struct ParticleInputError : InputError {
  using InputError::InputError;
};

// A run that went numerically wrong (NaN, particle out of the domain, ...): exit code 3.
struct NumericalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rheo
