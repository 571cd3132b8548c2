#include "run_log.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

#include "orbitank/model/joint_units.hpp"

namespace orbitank {

namespace {

const std::vector<std::string> kXyz = {"x", "y", "z"}, kXyzw = {"x", "y", "z", "w"},
                               kWrench = {"fx", "fy", "fz", "tx", "ty", "tz"};
const CsvRecorder::Units kM = {"m"}, kRad = {"rad"}, kOne = {"1"},
                         kWrenchUnits = {"N", "N", "N", "Nm", "Nm", "Nm"};

Vector3 RotationVector(const Quaternion& q) {
  Eigen::AngleAxisd aa(q.normalized());
  double a = aa.angle();
  Vector3 axis = aa.axis();
  if (a > M_PI) {
    a -= 2.0 * M_PI;
  }
  return axis * a;
}

}  // namespace

RunLog::RunLog(const Model& model, const Telemetry* telemetry, const Isometry3& X_tcp0,
               const Quaternion& q_base0, int nfaults, bool target)
    : telemetry_(telemetry),
      n_(model.njoints),
      nfaults_(nfaults),
      X_tcp0_(X_tcp0),
      q_base0_(q_base0) {
  if (telemetry_ != nullptr) channels_ = telemetry_->Channels();
  int total = 0;
  for (const auto& c : channels_) total += c.size;
  values_.assign(static_cast<std::size_t>(total), 0.0);
  const int n = n_;
  const auto pos = JointUnits(model, JointQuantity::kPosition);
  const auto vel = JointUnits(model, JointQuantity::kVelocity);
  const auto eff = JointUnits(model, JointQuantity::kEffort);
  c_t_ = csv_.AddColumn("t", "s");
  c_pd_ = csv_.AddColumns("p_des", kXyz, kM);
  c_qd_ = csv_.AddColumns("quat_des", kXyzw, kOne);
  c_pdr_ = csv_.AddColumns("p_des_rel", kXyz, kM);
  c_pr_ = csv_.AddColumns("p_rel", kXyz, kM);
  c_p_ = csv_.AddColumns("p", kXyz, kM);
  c_q_ = csv_.AddColumns("quat", kXyzw, kOne);
  c_ep_ = csv_.AddColumns("e_p", kXyz, kM);
  c_er_ = csv_.AddColumns("e_rot", kXyz, kRad);
  c_epn_ = csv_.AddColumn("e_p_norm", "m");
  c_ern_ = csv_.AddColumn("e_rot_angle", "rad");
  AddChannels(TelemetryGroup::kTaskError);
  c_qj_ = csv_.AddColumns("q", n, 1, pos);
  c_dq_ = csv_.AddColumns("dq", n, 1, vel);
  c_th_ = csv_.AddColumns("theta", n, 1, pos);
  c_dth_ = csv_.AddColumns("dtheta", n, 1, vel);
  c_tau_ = csv_.AddColumns("tau", n, 1, eff);
  c_u_ = csv_.AddColumns("u", n, 1, eff);
  AddChannels(TelemetryGroup::kJointTorque);
  c_tf_ = csv_.AddColumns("tau_f", n, 1, eff);
  AddChannels(TelemetryGroup::kTank);
  c_F_ = csv_.AddColumns("F_ext", kWrench, kWrenchUnits);
  AddChannels(TelemetryGroup::kTaskWrench);
  c_bp_ = csv_.AddColumns("base_p", kXyz, kM);
  c_bq_ = csv_.AddColumns("base_quat", kXyzw, kOne);
  c_br_ = csv_.AddColumns("base_rot", kXyz, kRad);
  c_bra_ = csv_.AddColumn("base_rot_angle", "rad");
  // Linear and angular momentum (about the world origin) of robot + target: constant without an
  // external wrench (a contact with the target is internal), whatever the arm does.
  c_h_ = csv_.AddColumns("momentum", kXyz, {"N s"});
  c_L_ = csv_.AddColumns("angular_momentum", kXyz, {"N m s"});
  if (target) {  // the floating target's pose (centre and attitude), for the replay
    c_tp_ = csv_.AddColumns("target_p", kXyz, kM);
    csv_.AddColumns("target_quat", kXyzw, kOne);
  }
  AddChannels(TelemetryGroup::kStorage);
  c_V_ = csv_.AddColumn("storage", "J");
  c_W_ = csv_.AddColumn("port_work", "J");
  c_pm_ = csv_.AddColumn("passivity_margin", "J");
  c_tm_ = csv_.AddColumn("true_energy_margin", "J");
  AddChannels(TelemetryGroup::kStiffness);
  c_Etot_ = csv_.AddColumn("E_plant", "J");
  c_Eact_ = csv_.AddColumn("E_actuator_work", "J");
  c_Efr_ = csv_.AddColumn("E_friction", "J");
  c_Eext_ = csv_.AddColumn("E_external_work", "J");
  c_Eres_ = csv_.AddColumn("E_balance_residual", "J");
  c_st_ = csv_.AddColumn("control_status", "bits");  // ControlStatus flags as an integer
  c_ev_ = csv_.AddColumn("event", "count");  // events applied so far: decimation cannot hide one
  c_ct_ = csv_.AddColumn("compute_us", "us");
  // faults[i] active: fault_<i> (1 or 0)
  if (nfaults_ > 0) c_fault_ = csv_.AddColumns("fault", nfaults_, 0, CsvRecorder::Units{"1"});
  AddChannels(TelemetryGroup::kOther);
  // 9 digits where 6 would not do: the poses (a 1.3 m position to 1 nm; the replay page and a
  // forward-kinematics check rebuild the TCP from q and the base), theta against q (the
  // deflection is 1e-4 of q) and the errors (their maxima are the metrics); the rest has 6.
  using Block = std::pair<int, int>;  // first column, count
  for (const Block& b : std::initializer_list<Block>{
           {c_t_, 1}, {c_pd_, 7}, {c_p_, 7}, {c_ep_, 8}, {c_qj_, n}, {c_th_, n}, {c_bp_, 7}})
    csv_.SetDigits(b.first, b.second, 9);
  if (c_tp_ >= 0) csv_.SetDigits(c_tp_, 7, 9);
}

void RunLog::AddChannels(TelemetryGroup group) {
  int offset = 0;
  for (const auto& c : channels_) {
    if (c.group == group) {
      const int column = !c.suffixes.empty() ? csv_.AddColumns(c.name, c.suffixes, c.units)
                         : c.size == 1 ? csv_.AddColumn(c.name, c.units.empty() ? "" : c.units[0])
                                       : csv_.AddColumns(c.name, c.size, 1, c.units);
      slots_.push_back({column, offset, c.size});
    }
    offset += c.size;
  }
}

void RunLog::WriteChannels() {
  if (telemetry_ == nullptr) return;
  telemetry_->Log(values_.data());
  for (const Slot& s : slots_)
    for (int i = 0; i < s.size; ++i)
      csv_.Set(s.column + i, values_[static_cast<std::size_t>(s.offset + i)]);
}

void RunLog::Write(const RunTick& tick, const Plant& plant, const MetricsAccumulator& metrics) {
  const MetricSample& s = tick.sample;
  const PoseReference& ref = tick.ref;
  const PlantState& st = plant.state();
  const Model& model = plant.model();
  csv_.Set(c_t_, s.t);
  csv_.Set(c_pd_, ref.p);
  csv_.Set(c_qd_, ref.q.coeffs());
  csv_.Set(c_p_, s.p);
  csv_.Set(c_pdr_, ref.p - X_tcp0_.translation());
  csv_.Set(c_pr_, s.p - X_tcp0_.translation());
  csv_.Set(c_q_, s.q.coeffs());
  csv_.Set(c_ep_, s.p - s.p_des);
  csv_.Set(c_er_, RotationVector(s.q * ref.q.conjugate()));
  csv_.Set(c_epn_, (s.p - s.p_des).norm());
  csv_.Set(c_ern_, RotationAngle(ref.q, s.q));
  csv_.Set(c_qj_, st.q.segment(model.joint_q_offset(), n_));
  csv_.Set(c_dq_, st.v.segment(model.joint_v_offset(), n_));
  csv_.Set(c_th_, st.theta);
  csv_.Set(c_dth_, st.dtheta);
  csv_.Set(c_tau_, plant.joint_torque());
  csv_.Set(c_u_, *s.u);
  csv_.Set(c_tf_, plant.friction_torque());
  csv_.Set(c_F_, s.F_ext);
  csv_.Set(c_bp_, s.p_base);
  csv_.Set(c_bq_, s.q_base.coeffs());
  const Vector3 br = RotationVector(s.q_base * q_base0_.conjugate());
  csv_.Set(c_br_, br);
  csv_.Set(c_bra_, br.norm());
  const Vector6 h = plant.TotalMomentum();
  csv_.Set(c_h_, h.head<3>());
  csv_.Set(c_L_, h.tail<3>());
  if (c_tp_ >= 0) {
    const Isometry3 X = plant.TargetPose();
    csv_.Set(c_tp_, X.translation());
    csv_.Set(c_tp_ + 3, Quaternion(X.rotation()).coeffs());
  }
  csv_.Set(c_V_, s.storage);
  csv_.Set(c_W_, metrics.port_work());
  csv_.Set(c_pm_, tick.has_storage ? metrics.current_margin() : 0.0);
  csv_.Set(c_tm_, tick.true_margin);
  const EnergyLedger& E = plant.energy();
  csv_.Set(c_Etot_, E.Total());
  csv_.Set(c_Eact_, E.actuator_work);
  csv_.Set(c_Efr_, E.friction_dissipation);
  csv_.Set(c_Eext_, E.external_work);
  csv_.Set(c_Eres_, E.Residual());
  csv_.Set(c_st_, static_cast<double>(tick.status));
  csv_.Set(c_ev_, static_cast<double>(tick.events));
  csv_.Set(c_ct_, s.compute_time * 1e6);
  const FaultMask active = plant.active_faults();
  for (int i = 0; i < nfaults_; ++i)
    csv_.Set(c_fault_ + i, static_cast<double>((active >> i) & 1u));
  WriteChannels();
  csv_.WriteRow();
}

}  // namespace orbitank
