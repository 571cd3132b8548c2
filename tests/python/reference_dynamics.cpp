// The C++ side of the binding tests (tests/python/test_dynamics.py): runs every rigid-body
// algorithm on the inputs given on the command line and prints the results as JSON (17 digits),
// so the tests compare each bound function with the C++ call on the same inputs.
//   orbitank_reference_dynamics MODEL FRAME q v a tau extra
// MODEL: builtin-floating | builtin-fixed | urdf-fixed:PATH | urdf-floating:PATH; vectors as
// comma-separated numbers ("-" for an empty extra_joint_inertia).
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace {

using namespace orbitank;

VectorX Parse(const std::string& s) {
  std::vector<double> x;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty() && item != "-") x.push_back(std::stod(item));
  return Eigen::Map<VectorX>(x.data(), static_cast<Eigen::Index>(x.size()));
}

Model ModelOf(const std::string& spec) {
  if (spec == "builtin-floating") return LoadBuiltinRobot(BaseType::kFloating).model;
  if (spec == "builtin-fixed") return LoadBuiltinRobot(BaseType::kFixed).model;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), path = spec.substr(colon + 1);
  return LoadUrdfModel(path, kind == "urdf-floating" ? BaseType::kFloating : BaseType::kFixed);
}

void Print(const char* key, const Eigen::MatrixXd& X, bool last = false) {
  std::printf("\"%s\": [", key);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    std::printf("%s[", i ? ", " : "");
    for (Eigen::Index j = 0; j < X.cols(); ++j) std::printf("%s%.17g", j ? ", " : "", X(i, j));
    std::printf("]");
  }
  std::printf("]%s\n", last ? "" : ",");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: %s MODEL FRAME q v a tau extra\n", argv[0]);
    return 1;
  }
  const Model model = ModelOf(argv[1]);
  Data data(model);
  const int frame = model.FrameIndex(argv[2]);
  const VectorX q = Parse(argv[3]), v = Parse(argv[4]), a = Parse(argv[5]), tau = Parse(argv[6]),
                extra = Parse(argv[7]);
  std::printf("{\n");
  ForwardKinematics(model, data, q, v);
  Print("frame_pose", data.X_WF[static_cast<std::size_t>(frame)].matrix());
  Print("body_pose_last", data.X_WB.back().matrix());
  Eigen::MatrixXd V(model.nbodies, 6);
  for (int i = 0; i < model.nbodies; ++i) V.row(i) = data.V_B[static_cast<std::size_t>(i)];
  Print("V_B", V);
  Matrix6X J(6, model.nv);
  FrameJacobian(model, data, frame, ReferenceFrame::kWorld, J);
  Print("J_world", J);
  FrameJacobian(model, data, frame, ReferenceFrame::kLocal, J);
  Print("J_local", J);
  Print("jdotv_world", FrameJdotV(model, data, frame, ReferenceFrame::kWorld).transpose());
  Print("jdotv_local", FrameJdotV(model, data, frame, ReferenceFrame::kLocal).transpose());
  Print("M", Crba(model, data, q));
  Print("nle", NonLinearEffects(model, data, q, v).transpose());
  Print("rnea", Rnea(model, data, q, v, a).transpose());
  Print("fd", ForwardDynamics(model, data, q, v, tau).transpose());
  Print("fd_crba", ForwardDynamicsCrba(model, data, q, v, tau).transpose());
  ComputeMomentumAndEnergy(model, data, q, v);
  Print("h_W", data.h_W.transpose());
  Print("com_W", data.com_W.transpose());
  Print("energy", Eigen::Vector2d(data.mass_total, data.kinetic_energy).transpose());
  ForwardKinematics(model, data, q);
  Crba(model, data, q);
  ComputeReducedDynamics(model, data, frame, extra, true);
  Print("M_sigma", data.M_sigma);
  Print("J_gen", data.J_gen);
  Print("Lambda_sigma", data.Lambda_sigma);
  VectorX q1(model.nq), dv(model.nv), qn = q;
  Integrate(model, q, v, q1);
  Print("integrate", q1.transpose());
  Difference(model, q, q1 * 1.0, dv);
  Print("difference", dv.transpose());
  qn.head(model.floating() ? 7 : 0) *= 1.5;
  NormalizeConfiguration(model, qn);
  Print("normalized", qn.transpose(), true);
  std::printf("}\n");
  return 0;
}
