#pragma once
// Procedural volumes with closed-form values (Open VKL style): the built-in demo.
#include <focal/volume/volume.h>

namespace focal {

/// The built-in demo: `size`³ voxels of 1 mm, values in [0,1]. Seen from the front
/// (anterior, +y), it holds a sphere near the camera, a torus in the middle, a
/// fine-checkered plate at the back, and a semi-transparent cloud (value ≈ 0.3) off-centre —
/// objects at clearly different depths so depth of field shows.
Volume make_demo_volume(int size = 160);

} // namespace focal
