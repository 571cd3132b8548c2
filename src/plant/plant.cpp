// The plant simulator: the public Plant runs the stages on a PlantModel / PlantData pair, in the
// spirit of MuJoCo's mj_step. One control tick (docs/plant.md, "Stages"):
//   Sense      sensor_stage.cpp    ideal readings -> noise, quantization, delay
//              fault_stage.cpp     injected sensor faults
//   Step       actuation.cpp       check, saturate, rate-limit and hold u; hold tau_B
//              fault_stage.cpp     injected actuator faults (limp, limits, brake)
//              multirate only:     slow_terms.cpp: M_s^-1, bias, contacts at 3 nodes (predictor)
//              per substep:
//                actuation.cpp     stick/slip break-away
//                integration.cpp   RK4 (RKMK) of eqs. (1)-(3) + free bodies: forward.cpp
//                                  (rk4) or split_forward.cpp on the slow nodes (multirate)
//                actuation.cpp     stick/slip sticking
//                check_state.cpp   finite, speed and deflection limits (rollback on failure)
//              outputs.cpp         kinematics, torques, wrenches, stored energies
#include "orbitank/plant/plant.hpp"

#include <algorithm>

#include "actuation.hpp"
#include "integration.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "outputs.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"
#include "sensor_stage.hpp"
#include "slow_terms.hpp"

namespace orbitank {

const char* ToString(PlantStatus status) {
  switch (status) {
    case PlantStatus::kOk:
      return "ok";
    case PlantStatus::kBadCommand:
      return "bad command";
    case PlantStatus::kNonFinite:
      return "non-finite";
    case PlantStatus::kDiverged:
      return "diverged";
    case PlantStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

Plant::Plant(const Robot& robot, const PlantOptions& options)
    : model_(std::make_unique<const plant::PlantModel>(robot, options)),
      data_(std::make_unique<plant::PlantData>(*model_)) {
  const Robot& r = model_->robot;
  const int n = model_->n;
  Reset(RestState(r.q_home.size() == n ? r.q_home : VectorX::Zero(n)));
}

Plant::~Plant() = default;

PlantState Plant::RestState(ConstRefVectorX q_joints) const {
  const Model& model = model_->model();
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(q_joints.size() == n, "plant: RestState: expected ", n,
                        " joint positions, got ", q_joints.size());
  ORBITANK_THROW_UNLESS(q_joints.allFinite(), "plant: RestState: joint positions must be finite");
  PlantState s;
  s.t = 0.0;
  s.q = model.Neutral();
  s.q.tail(n) = q_joints;
  s.v.setZero(model.nv);
  s.theta = q_joints;
  if (!model.gravity.isZero(0.0)) {
    // Static equilibrium under gravity: K (theta - q) = g(q) (joint part of C v + g at v = 0).
    Data d(model);
    const VectorX& g = NonLinearEffects(model, d, s.q, s.v);
    for (int j = 0; j < n; ++j) {
      s.theta[j] += g[model.joint_v_offset() + j] / model_->robot.drives[j].stiffness;
    }
  }
  s.dtheta.setZero(n);
  s.friction_z.setZero(n);
  s.slip.setZero(n);
  s.u.setZero(n);
  const TargetBody& target = model_->options.target;
  if (target.enabled) {
    s.target_position_W = target.position_W;
    s.target_attitude = target.attitude;
    s.target_twist = target.twist;
  }
  return s;
}

void Plant::Reset(const PlantState& s) {
  const plant::PlantModel& m = *model_;
  plant::PlantData& d = *data_;
  const int n = m.n;
  ORBITANK_THROW_UNLESS(
      s.q.size() == m.nq && s.v.size() == m.nv && s.theta.size() == n && s.dtheta.size() == n,
      "plant: Reset: state sizes must be q ", m.nq, ", v ", m.nv, ", theta/dtheta ", n, " (got ",
      s.q.size(), ", ", s.v.size(), ", ", s.theta.size(), ", ", s.dtheta.size(), ")");
  ORBITANK_THROW_UNLESS(s.q.allFinite() && s.v.allFinite() && s.theta.allFinite() &&
                            s.dtheta.allFinite() && std::isfinite(s.t),
                        "plant: Reset: the state must be finite");
  PlantState& st = d.state;
  st = s;
  if (st.friction_z.size() != n) st.friction_z.setZero(n);
  if (st.u.size() != n) st.u.setZero(n);
  if (st.slip.size() != n) st.slip.setZero(n);
  for (int j = 0; j < n; ++j) {
    // A moving motor is slipping, whatever the given mode says.
    if (st.dtheta[j] != 0.0) st.slip[j] = st.dtheta[j] > 0.0 ? 1.0 : -1.0;
    if (st.slip[j] != 0.0) st.slip[j] = st.slip[j] > 0.0 ? 1.0 : -1.0;
  }
  if (m.floating) NormalizeConfiguration(m.model(), st.q);
  st.target_attitude.normalize();
  d.u = st.u;
  d.tau_B.setZero();
  d.tick = 0;
  d.slow.carry = false;
  d.last_ddq.setZero();
  d.last_ddth.setZero();
  d.status = PlantStatus::kOk;
  d.error[0] = '\0';
  d.info = PlantStepInfo{};
  plant::UpdateOutputs(m, &d);
  d.ledger.Restart();
  if (m.floating) d.attitude.Reset(d.data.X_WB[0].linear());
  // Fill the sensor delay line with the initial reading.
  plant::IdealMeasurement(m, &d);
  d.sensors.Reset(d.ideal);
  d.faults.Reset();
  std::fill(d.locked.begin(), d.locked.end(), std::uint8_t{0});
  d.sensed_tick = -1;
  d.backup = st;
  d.backup_ledger = d.ledger;
  d.predicted_mid = st;  // sized here, so that the step allocates nothing
}

void Plant::SetFaults(const std::vector<Fault>& faults) {
  data_->faults = plant::FaultInjector(faults, model_->n, model_->ft_frame >= 0);
  std::fill(data_->locked.begin(), data_->locked.end(), std::uint8_t{0});
  data_->sensed_tick = -1;  // the next Sense takes a new sample with the faults
}

const std::vector<Fault>& Plant::faults() const { return data_->faults.faults(); }
FaultMask Plant::active_faults() const { return data_->faults.active(); }

void Plant::Sense(Measurement* meas) { plant::Sense(*model_, data_.get(), meas); }

PlantStatus Plant::Step(const Command& cmd) {
  const plant::PlantModel& m = *model_;
  plant::PlantData& d = *data_;
  if (d.status != PlantStatus::kOk) return PlantStatus::kStopped;
  if (!plant::AcceptCommand(m, cmd, &d)) return PlantStatus::kBadCommand;
  d.info = PlantStepInfo{};
  plant::HoldMotorTorque(m, cmd, &d);
  plant::ApplyActuatorFaults(m, &d);
  plant::HoldBaseTorque(m, &d);
  d.backup = d.state;
  d.backup_ledger = d.ledger;

  if (m.options.integrator == PlantIntegrator::kMultirate) plant::PrepareSlowTerms(m, &d);
  const PlantStatus fail = plant::Advance(m, m.options.substeps, true, &d);
  if (fail != PlantStatus::kOk) {  // keep the last finite state
    d.slow.carry = false;
    d.state = d.backup;
    d.ledger = d.backup_ledger;
    d.status = fail;
    plant::UpdateOutputs(m, &d);
    return fail;
  }
  ++d.tick;
  d.slow.carry = m.options.integrator == PlantIntegrator::kMultirate;
  plant::UpdateOutputs(m, &d);
  return PlantStatus::kOk;
}

PlantStatus Plant::RunTick(Controller& controller, Measurement* m, Command* cmd,
                           std::uint32_t* control_status) {
  Sense(m);
  const std::uint32_t bits = controller.Update(*m, model_->control_dt, cmd);
  if (control_status != nullptr) *control_status = bits;
  return Step(*cmd);
}

Vector6 Plant::ExternalWrenchOnFrame(int frame) const {
  for (std::size_t i = 0; i < model_->sites.size(); ++i) {
    if (model_->sites[i].frame == frame) return data_->sites[i].F;
  }
  return Vector6::Zero();
}

Vector6 Plant::ExternalWrenchOnTcp() const {
  return ExternalWrenchOnFrame(model_->model().tcp_frame);
}

Vector6 Plant::TotalMomentum() const { return plant::TotalMomentum(*model_, *data_); }

Isometry3 Plant::TargetPose() const {
  Isometry3 X = Isometry3::Identity();
  if (model_->options.target.enabled) {
    X.linear() = data_->state.target_attitude.toRotationMatrix();
    X.translation() = data_->state.target_position_W;
  }
  return X;
}

const PlantState& Plant::state() const { return data_->state; }
double Plant::time() const { return data_->state.t; }
double Plant::control_dt() const { return model_->control_dt; }
int Plant::substeps() const { return model_->options.substeps; }
const EnergyLedger& Plant::energy() const { return data_->ledger; }
PlantStatus Plant::status() const { return data_->status; }
std::string_view Plant::last_error() const { return std::string_view(data_->error.data()); }
const PlantStepInfo& Plant::step_info() const { return data_->info; }
const Data& Plant::data() const { return data_->data; }
const Robot& Plant::robot() const { return model_->robot; }
const Model& Plant::model() const { return model_->robot.model; }
const PlantOptions& Plant::options() const { return model_->options; }
const VectorX& Plant::joint_torque() const { return data_->tau; }
const VectorX& Plant::friction_torque() const { return data_->tau_f; }
const VectorX& Plant::applied_torque() const { return data_->state.u; }

}  // namespace orbitank
