#pragma once
// 3-D rays and their hits for ray casting the simulated world.

namespace saferpath::sim {

// A 3-D vector or point in the world frame (x, y in the floor plane, z up), metres.
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// What a ray hit: the ray parameter t (the hit is origin + t * direction, so t is in units of
// the direction's length), the unit outward surface normal, and what was hit.
struct RayHit {
  static constexpr int kFloor = -1;
  double t = 0.0;
  Vec3 normal{0.0, 0.0, 1.0};
  int obstacle = kFloor;  // index into World::obstacles(), or kFloor for the floor plane
};

}  // namespace saferpath::sim
