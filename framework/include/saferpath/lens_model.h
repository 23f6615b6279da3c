#pragma once
// The lens of the camera model, written once: normalised image coordinates (xn, yn) ->
// OpenCV's 5-coefficient Brown–Conrady distortion -> pixel. Every projection uses it:
// CameraModel::project() and project_ground_with_jacobian(), GroundProjector::project(), and
// the TSM's vectorised batch look-up. It is a template over an arithmetic A with A::D (the
// number type), A::set(double), A::add(D, D) and A::mul(D, D) — the shape of plugins/simd's lane
// operations, and of ScalarArithmetic (camera_model.h) — so every instantiation performs the
// same IEEE operations in the same order and gives the same bits.
//
// Plain data and templates only, no function of its own: the per-instruction-set translation
// units include it and instantiate it with their own (internal) lane types (plugins/simd).

namespace saferpath {

// Intrinsics and distortion as plain data: focal lengths and principal point in pixels, the
// distortion coefficients in OpenCV's order (k1, k2, p1, p2, k3).
struct LensCoefficients {
  double fx = 1.0, fy = 1.0, cx = 0.0, cy = 0.0;
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
};

// The ground plane's projection as plain data: robot-frame ground points (x, y, 0) map affinely
// to camera coordinates X = a[0] x + a[1] y + a[2], Y = a[3] x + ..., Z = a[6] x + ... + a[8];
// then (X / Z, Y / Z) goes through the lens. `fov_r2` bounds r2 for the field-of-view test.
// GroundProjector keeps one; the TSM's batch look-up embeds one.
struct GroundProjectionCoefficients {
  double a[9] = {};
  LensCoefficients lens;
  double fov_r2 = 0.0;
};

// The coefficients in A's number type (broadcast once for vector code), with the two products
// the formula reuses.
template <class A>
struct LensTerms {
  using D = typename A::D;
  explicit LensTerms(const LensCoefficients& c)
      : fx(A::set(c.fx)), fy(A::set(c.fy)), cx(A::set(c.cx)), cy(A::set(c.cy)), k1(A::set(c.k1)),
        k2(A::set(c.k2)), k3(A::set(c.k3)), p1(A::set(c.p1)), p2(A::set(c.p2)), one(A::set(1.0)),
        two(A::set(2.0)), two_p1(A::mul(two, p1)), two_p2(A::mul(two, p2)) {}
  D fx, fy, cx, cy, k1, k2, k3, p1, p2, one, two, two_p1, two_p2;
};

// One point through the lens: r2 = xn^2 + yn^2 (what the field-of-view tests compare), the
// radial factor 1 + k1 r2 + k2 r2^2 + k3 r2^3, the distorted point (xd, yd) and its pixel (u, v).
template <class A>
struct LensPoint {
  typename A::D r2, radial, xd, yd, u, v;
};

template <class A>
LensPoint<A> through_lens(const LensTerms<A>& t, typename A::D xn, typename A::D yn) {
  LensPoint<A> p;
  p.r2 = A::add(A::mul(xn, xn), A::mul(yn, yn));
  p.radial = A::add(t.one, A::mul(p.r2, A::add(t.k1, A::mul(p.r2, A::add(t.k2, A::mul(p.r2, t.k3))))));
  // xd = xn radial + 2 p1 xn yn + p2 (r2 + 2 xn^2);  yd = yn radial + p1 (r2 + 2 yn^2) + 2 p2 xn yn
  p.xd = A::add(A::add(A::mul(xn, p.radial), A::mul(A::mul(t.two_p1, xn), yn)),
                A::mul(t.p2, A::add(p.r2, A::mul(A::mul(t.two, xn), xn))));
  p.yd = A::add(A::add(A::mul(yn, p.radial), A::mul(t.p1, A::add(p.r2, A::mul(A::mul(t.two, yn), yn)))),
                A::mul(A::mul(t.two_p2, xn), yn));
  p.u = A::add(A::mul(t.fx, p.xd), t.cx);
  p.v = A::add(A::mul(t.fy, p.yd), t.cy);
  return p;
}

}  // namespace saferpath
