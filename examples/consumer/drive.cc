// Drives the kinematic car in a circle with kinoplan's dynamics library.
#include <cstdio>

#include "dynamics/integrator.h"
#include "dynamics/kinematic_car.h"

int main() {
  kinoplan::KinematicCar car;
  kinoplan::StateVector x(4);
  x << 0, 0, 0, 1;  // at the origin, heading +x at 1 m/s
  kinoplan::ControlVector u(2);
  u << 0.5, 0;  // turn at 0.5 rad/s
  x = kinoplan::Rk4Integrate(car, x, u, u, 4 * M_PI, 400);  // one full circle
  std::printf("after one circle: x = %.6f, y = %.6f\n", x[0], x[1]);
  return 0;
}
