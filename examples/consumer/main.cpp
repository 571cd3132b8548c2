// Downstream use of an installed orbitank: load the built-in robot and compute its mass matrix;
// the report library links too.
#include <cstdio>

#include <orbitank/common/version.hpp>
#include <orbitank/dynamics/algorithms.hpp>
#include <orbitank/report/report.hpp>
#include <orbitank/robot/robot_loader.hpp>

int main() {
  const orbitank::Robot robot = orbitank::LoadBuiltinRobot();
  orbitank::Data data(robot.model);
  const orbitank::VectorX q = robot.model.Neutral();
  const auto& M = orbitank::Crba(robot.model, data, q);
  std::printf("orbitank %s\n", orbitank::Version());
  std::printf("%s: nq=%d nv=%d, total mass %.3f kg\n", robot.name.c_str(), robot.model.nq,
              robot.model.nv, M(0, 0));
  std::printf("gnuplot for the report: %s\n", orbitank::GnuplotAvailable() ? "yes" : "no");
  return M(0, 0) > 0.0 ? 0 : 1;
}
