// Hertz head-on impact of two equal spheres without damping (MODEL §4), against the closed-form
// Hertz solution (Johnson, Contact Mechanics, §11.4):
//   duration  t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
//   max overlap d_m = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),  F_max = 4/3 E* sqrt(R*) d_m^(3/2)
// with m* = m/2, R* = R/2, 1/E* = 2 (1 - nu^2)/E, v the approach speed.
#include "TestScene.hpp"
#include "engines/HertzLaw.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace spall;

TEST_CASE("Hertz impact of two equal spheres matches the closed form") {
  const double R = 1e-6, v = 10.0, E = 200e9, nu = 0.3, rho = 8000;
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double mStar = m / 2, rStar = R / 2, eStar = E / (2 * (1 - nu * nu));
  const double tc = 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
  const double dMax = std::pow(15 * mStar * v * v / (16 * eStar * std::sqrt(rStar)), 0.4);
  const double fMax = 4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(dMax, 1.5);
  const double dt = tc / 4000;
  char ini[1024];
  std::snprintf(ini, sizeof ini, R"(
[material.0]
E = %g
nu = %g
rho = %g
[sphere.a]
group = particle
radius = %g
position = 0 0 0
velocity = %g 0 0
[sphere.b]
group = particle
radius = %g
position = %.17g 0 0
velocity = %g 0 0
[engines]
list = collider hertz_law rk4
[rk4]
dt = %.17g
)",
                E, nu, rho, R, v / 2, R, 2 * R + 0.5 * v * dt, -v / 2, dt);
  auto s = test::sceneFromIni(ini);
  const auto* hertz = s->find<HertzLaw>();
  const Bodies& b = s->bodies;
  auto overlap = [&] { return 2 * R - (b.x[1] - b.x[0]).norm(); };
  double tStart = -1, tEnd = -1, peak = 0, prev = overlap();
  for (int k = 0; k < 20000 && tEnd < 0; ++k) {
    const double t0 = s->time;
    s->step();
    const double now = overlap();
    peak = std::max(peak, hertz->contactForceOn(*s, 1).norm());
    // Contact start and end by linear interpolation of the overlap between steps.
    if (prev <= 0 && now > 0) tStart = t0 + dt * (-prev) / (now - prev);
    if (prev > 0 && now <= 0) tEnd = t0 + dt * prev / (prev - now);
    prev = now;
  }
  REQUIRE(tStart >= 0);
  REQUIRE(tEnd > tStart);
  const double duration = tEnd - tStart;
  const double rebound = (b.v[1] - b.v[0]).x();
  INFO("t_c " << duration << " vs " << tc << ", rebound " << rebound << ", F_max " << peak << " vs "
              << fMax);
  CHECK(duration == Approx(tc).epsilon(0.01)); // issue: within 1 %
  CHECK(rebound == Approx(v).epsilon(0.005));  // elastic: rebound speed = impact speed
  CHECK(peak == Approx(fMax).epsilon(0.001));  // 4000 steps per contact resolve the peak
}
