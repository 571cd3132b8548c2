#include "sensors.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank::plant {

SensorModel::SensorModel(const SensorOptions& options, std::uint64_t seed, int n, bool has_wrench)
    : options_(options), seed_(seed), has_wrench_(has_wrench) {
  options.Validate(ParamPath("plant.sensors"));
  line_.resize(options.delay_ticks + 1);
  for (Measurement& m : line_) m.Resize(n);
  rng_.seed(seed_);
}

double SensorModel::Channel(const SensorChannel& c, double x) {
  if (c.noise_stddev > 0.0) x += c.noise_stddev * normal_(rng_);
  if (c.quantum > 0.0) x = c.quantum * std::round(x / c.quantum);
  return x;
}

void SensorModel::Corrupt(const Measurement& ideal, Measurement* m) {
  *m = ideal;  // same sizes: Eigen assigns in place, no allocation
  const int n = static_cast<int>(ideal.theta.size());
  for (int j = 0; j < n; ++j) {
    m->theta[j] = Channel(options_.theta, ideal.theta[j]);
    m->dtheta[j] = Channel(options_.dtheta, ideal.dtheta[j]);
    m->tau[j] = Channel(options_.tau, ideal.tau[j]);
    m->dtau[j] = Channel(options_.dtau, ideal.dtau[j]);
  }
  for (int k = 0; k < 3; ++k) {
    m->X_WB.translation()[k] = Channel(options_.base_position, ideal.X_WB.translation()[k]);
    m->V_B[k] = Channel(options_.base_linear_velocity, ideal.V_B[k]);
    m->V_B[3 + k] = Channel(options_.base_angular_velocity, ideal.V_B[3 + k]);
  }
  if (options_.base_attitude.noise_stddev > 0.0) {
    Vector3 dphi;
    for (int k = 0; k < 3; ++k) dphi[k] = options_.base_attitude.noise_stddev * normal_(rng_);
    const double angle = dphi.norm();
    if (angle > 0.0) {
      const Matrix3 R =
          ideal.X_WB.linear() * Eigen::AngleAxisd(angle, dphi / angle).toRotationMatrix();
      m->X_WB.linear() = R;
    }
  }
  m->has_wrench = has_wrench_;
  if (has_wrench_) {
    for (int k = 0; k < 3; ++k) {
      m->F_sensor[k] = Channel(options_.ft_force, ideal.F_sensor[k]);
      m->F_sensor[3 + k] = Channel(options_.ft_torque, ideal.F_sensor[3 + k]);
    }
  } else {
    m->F_sensor.setZero();
  }
}

void SensorModel::Reset(const Measurement& ideal) {
  rng_.seed(seed_);
  normal_.reset();
  for (Measurement& m : line_) Corrupt(ideal, &m);
  head_ = 0;
}

void SensorModel::Sample(const Measurement& ideal, Measurement* out) {
  const int size = static_cast<int>(line_.size());
  head_ = (head_ + 1) % size;
  Corrupt(ideal, &line_[head_]);
  // The oldest sample in the ring is the one taken delay_ticks samples ago.
  const int read = (head_ + 1) % size;
  *out = line_[read];
}

}  // namespace orbitank::plant
