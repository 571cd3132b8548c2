#include "testing/random_model.hpp"

#include <cmath>
#include <string>

namespace orbitank::testing {
namespace {

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Matrix3 Rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Vector3::UnitZ()) * Eigen::AngleAxisd(p, Vector3::UnitY()) *
          Eigen::AngleAxisd(r, Vector3::UnitX()))
      .toRotationMatrix();
}

BodyInertia MakeInertia(double m, const Vector3& com, const Vector3& diag) {
  BodyInertia b;
  b.mass = m;
  b.com = com;
  b.inertia_com = diag.asDiagonal();
  return b;
}

}  // namespace

void FinalizeModel(Model& model) {
  const int nb = model.nbodies;
  model.njoints = nb - 1;
  const int qo = model.floating() ? 7 : 0;
  const int vo = model.floating() ? 6 : 0;
  model.nq = qo + model.njoints;
  model.nv = vo + model.njoints;
  model.idx_q.assign(static_cast<std::size_t>(nb), -1);
  model.idx_v.assign(static_cast<std::size_t>(nb), -1);
  for (int i = 1; i < nb; ++i) {
    model.idx_q[static_cast<std::size_t>(i)] = qo + i - 1;
    model.idx_v[static_cast<std::size_t>(i)] = vo + i - 1;
  }
  model.joint_names.resize(static_cast<std::size_t>(model.njoints));
  for (int j = 0; j < model.njoints; ++j) model.joint_names[static_cast<std::size_t>(j)] = "joint_" + std::to_string(j + 1);
  model.q_lower = VectorX::Constant(model.njoints, -3.0);
  model.q_upper = VectorX::Constant(model.njoints, 3.0);
  model.velocity_limit = VectorX::Constant(model.njoints, 2.0);
  model.effort_limit = VectorX::Constant(model.njoints, 300.0);
  if (model.body_names.size() != static_cast<std::size_t>(nb)) {
    model.body_names.resize(static_cast<std::size_t>(nb));
    for (int i = 0; i < nb; ++i) model.body_names[static_cast<std::size_t>(i)] = "body_" + std::to_string(i);
  }
}

Model MakeIiwaLikeModel(BaseType base) {
  Model m;
  m.name = "iiwa_like";
  m.base_type = base;
  m.nbodies = 8;
  const double pi = 3.14159265358979323846;
  m.parent = {-1, 0, 1, 2, 3, 4, 5, 6};
  m.joint_type.assign(8, JointType::kRevolute);
  m.axis.assign(8, Vector3::UnitZ());
  m.X_PJ.assign(8, Isometry3::Identity());
  m.inertia.resize(8);
  // Base: 800 kg bus, inertia diag(350, 400, 300) about its COM at the base origin; the mount
  // link (5 kg) of the arm merged in at (0.6, 0, 0.8) + its COM (-0.1, 0, 0.07).
  {
    const double mb = 800.0;
    const double ml = 5.0;
    const Vector3 cl(0.6 - 0.1, 0.0, 0.8 + 0.07);
    const double mt = mb + ml;
    const Vector3 c = (ml * cl) / mt;
    Matrix3 I = Vector3(350.0, 400.0, 300.0).asDiagonal();
    // parallel-axis shifts of both parts to the common COM
    const Vector3 d0 = -c;
    const Vector3 d1 = cl - c;
    I += mb * (d0.squaredNorm() * Matrix3::Identity() - d0 * d0.transpose());
    I += Matrix3(Vector3(0.05, 0.06, 0.03).asDiagonal());
    I += ml * (d1.squaredNorm() * Matrix3::Identity() - d1 * d1.transpose());
    m.inertia[0].mass = mt;
    m.inertia[0].com = c;
    m.inertia[0].inertia_com = I;
  }
  const double xyz[7][3] = {{0, 0, 0.1575}, {0, 0, 0.2025}, {0, 0.2045, 0}, {0, 0, 0.2155},
                            {0, 0.1845, 0}, {0, 0, 0.2155}, {0, 0.081, 0}};
  const double rpy[7][3] = {{0, 0, 0},        {pi / 2, 0, pi}, {pi / 2, 0, pi}, {pi / 2, 0, 0},
                            {-pi / 2, pi, 0}, {pi / 2, 0, 0},  {-pi / 2, pi, 0}};
  const double mass[7] = {5.76, 6.35, 3.5, 3.5, 3.5, 1.8, 1.2};
  const double com[7][3] = {{0, -0.03, 0.12},    {0.0003, 0.059, 0.042}, {0, 0.03, 0.13},
                            {0, 0.067, 0.034},   {0.0001, 0.021, 0.076}, {0, 0.0006, 0.0004},
                            {0, 0, 0.02}};
  const double inert[7][3] = {{0.033, 0.0333, 0.0123}, {0.0305, 0.0304, 0.011},
                              {0.025, 0.0238, 0.0076}, {0.017, 0.0164, 0.006},
                              {0.01, 0.0087, 0.00449}, {0.0049, 0.0047, 0.0036},
                              {0.001, 0.001, 0.001}};
  for (int j = 0; j < 7; ++j) {
    const auto k = static_cast<std::size_t>(j + 1);
    Isometry3 X = Isometry3::Identity();
    X.linear() = Rpy(rpy[j][0], rpy[j][1], rpy[j][2]);
    X.translation() = Vector3(xyz[j][0], xyz[j][1], xyz[j][2]);
    if (j == 0) X.translation() += Vector3(0.6, 0.0, 0.8);  // mount on the base
    m.X_PJ[k] = X;
    m.inertia[k] = MakeInertia(mass[j], Vector3(com[j][0], com[j][1], com[j][2]),
                               Vector3(inert[j][0], inert[j][1], inert[j][2]));
  }
  m.body_names = {"base", "link1", "link2", "link3", "link4", "link5", "link6", "link7"};
  FinalizeModel(m);
  Frame tcp;
  tcp.name = "tcp";
  tcp.body = 7;
  tcp.X_BF.translation() = Vector3(0.0, 0.0, 0.045);
  m.frames.push_back(tcp);
  m.tcp_frame = 0;
  m.gravity = base == BaseType::kFixed ? Vector3(0.0, 0.0, -9.81) : Vector3::Zero();
  return m;
}

Matrix3 RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  Quaternion q(n01(rng), n01(rng), n01(rng), n01(rng));
  q.normalize();
  return q.toRotationMatrix();
}

Model MakeRandomModel(std::uint32_t seed, const RandomModelOptions& options) {
  std::mt19937 rng(seed);
  Model m;
  m.name = "random_" + std::to_string(seed);
  m.base_type = options.base;
  m.nbodies = options.njoints + 1;
  const auto nb = static_cast<std::size_t>(m.nbodies);
  m.parent.assign(nb, -1);
  m.joint_type.assign(nb, JointType::kRevolute);
  m.axis.assign(nb, Vector3::UnitZ());
  m.X_PJ.assign(nb, Isometry3::Identity());
  m.inertia.resize(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const bool base = i == 0;
    const double mass = base ? Uniform(rng, 50.0, 500.0) : Uniform(rng, 0.5, 20.0);
    const double s = base ? 1.0 : 0.3;
    const Vector3 box(Uniform(rng, 0.05, 1.0) * s, Uniform(rng, 0.05, 1.0) * s, Uniform(rng, 0.05, 1.0) * s);
    const Vector3 d(mass / 12.0 * (box.y() * box.y() + box.z() * box.z()),
                    mass / 12.0 * (box.x() * box.x() + box.z() * box.z()),
                    mass / 12.0 * (box.x() * box.x() + box.y() * box.y()));
    const Matrix3 R = RandomRotation(rng);
    m.inertia[i].mass = mass;
    m.inertia[i].com = Vector3(Uniform(rng, -0.3, 0.3), Uniform(rng, -0.3, 0.3), Uniform(rng, -0.3, 0.3));
    m.inertia[i].inertia_com = R * d.asDiagonal() * R.transpose();
    if (base) continue;
    const int ii = static_cast<int>(i);
    m.parent[i] = (ii == 1 || Uniform(rng, 0.0, 1.0) >= options.branch_probability)
                      ? ii - 1
                      : std::uniform_int_distribution<int>(0, ii - 1)(rng);
    m.joint_type[i] = Uniform(rng, 0.0, 1.0) < options.prismatic_probability ? JointType::kPrismatic
                                                                            : JointType::kRevolute;
    if (Uniform(rng, 0.0, 1.0) < 0.4) {
      const int k = std::uniform_int_distribution<int>(0, 2)(rng);
      m.axis[i] = Vector3::Unit(k) * (Uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0);
    } else {
      std::normal_distribution<double> n01(0.0, 1.0);
      m.axis[i] = Vector3(n01(rng), n01(rng), n01(rng)).normalized();
    }
    m.X_PJ[i].linear() = RandomRotation(rng);
    m.X_PJ[i].translation() = Vector3(Uniform(rng, -0.5, 0.5), Uniform(rng, -0.5, 0.5), Uniform(rng, -0.5, 0.5));
  }
  FinalizeModel(m);
  Frame tcp;
  tcp.name = "tcp";
  tcp.body = m.nbodies - 1;
  tcp.X_BF.linear() = RandomRotation(rng);
  tcp.X_BF.translation() = Vector3(Uniform(rng, -0.2, 0.2), Uniform(rng, -0.2, 0.2), Uniform(rng, -0.2, 0.2));
  m.frames.push_back(tcp);
  m.tcp_frame = 0;
  if (options.base == BaseType::kFixed) {
    m.X_W_base.linear() = RandomRotation(rng);
    m.X_W_base.translation() = Vector3(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1));
  }
  m.gravity = options.gravity ? Vector3(Uniform(rng, -2, 2), Uniform(rng, -2, 2), -9.81) : Vector3::Zero();
  return m;
}

VectorX RandomConfiguration(const Model& model, std::mt19937& rng) {
  VectorX q = VectorX::Zero(model.nq);
  if (model.floating()) {
    q.head<3>() = RandomVector(3, rng, 1.0);
    std::normal_distribution<double> n01(0.0, 1.0);
    Quaternion quat(n01(rng), n01(rng), n01(rng), n01(rng));
    quat.normalize();
    q.segment<4>(3) = quat.coeffs();
  }
  for (int i = 1; i < model.nbodies; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double range = model.joint_type[k] == JointType::kPrismatic ? 0.5 : 3.14159265358979;
    q[model.idx_q[k]] = Uniform(rng, -range, range);
  }
  return q;
}

VectorX RandomVector(int n, std::mt19937& rng, double scale) {
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = Uniform(rng, -scale, scale);
  return v;
}

}  // namespace orbitank::testing
