"""Type stubs of the extension orbitank._orbitank (docs/python.md). Arrays are float64 numpy
arrays; n = joints, nq/nv = configuration/velocity sizes of the model."""
from typing import Any, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike
Frame = Union[int, str]
Reference = Literal["world", "local"]
Params = Optional[dict[str, Any]]

class ConfigError(ValueError): ...

class Model:
    name: str
    base: Literal["floating", "fixed"]
    floating: bool
    nq: int
    nv: int
    njoints: int
    nbodies: int
    body_names: list[str]
    parent: list[int]
    joint_names: list[str]
    q_lower: Array
    q_upper: Array
    velocity_limit: Array
    effort_limit: Array
    gravity: Array
    frame_names: list[str]
    tcp_frame: int
    joint_q_offset: int
    joint_v_offset: int
    def frame_index(self, name: str) -> int: ...
    def neutral(self) -> Array: ...

class Data:
    M: Array
    nle: Array
    tau: Array
    ddq: Array
    h_W: Array
    com_W: Array
    mass_total: float
    kinetic_energy: float
    M_sigma: Array
    J_gen: Array
    Lambda_sigma: Array
    X_WB: Array
    X_WF: Array
    V_B: Array
    def __init__(self, model: Model) -> None: ...

class Robot:
    name: str
    source: str
    model: Model
    njoints: int
    q_home: Array
    ft_sensor_frame: int
    def stiffness(self) -> Array: ...
    def motor_inertia(self) -> Array: ...
    def joint_damping(self) -> Array: ...
    def gear_ratio(self) -> Array: ...
    def max_motor_torque(self) -> Array: ...
    def soft_velocity_limit(self) -> Array: ...
    def home_configuration(self) -> Array: ...

def builtin_robot(base: Literal["floating", "fixed"] = "floating") -> Robot: ...
def load_robot(urdf_path: str, yaml_path: str) -> Robot: ...
def load_robot_from_strings(urdf: str, yaml: str, urdf_name: str = ...,
                            yaml_name: str = ...) -> Robot: ...
def to_fixed_base(robot: Robot, gravity: ArrayLike) -> Robot: ...
def load_urdf_model(urdf_path: str, base: Literal["floating", "fixed"] = "fixed") -> Model: ...
def load_urdf_model_from_string(urdf: str, base: str = "fixed", name: str = ...) -> Model: ...

def forward_kinematics(model: Model, data: Data, q: ArrayLike,
                       v: Optional[ArrayLike] = None) -> None: ...
def frame_pose(model: Model, data: Data, frame: Frame) -> Array: ...
def body_pose(model: Model, data: Data, body: int) -> Array: ...
def frame_jacobian(model: Model, data: Data, frame: Frame,
                   reference: Reference = "world") -> Array: ...
def frame_jdot_v(model: Model, data: Data, frame: Frame,
                 reference: Reference = "world") -> Array: ...
def crba(model: Model, data: Data, q: ArrayLike) -> Array: ...
def nonlinear_effects(model: Model, data: Data, q: ArrayLike, v: ArrayLike) -> Array: ...
def rnea(model: Model, data: Data, q: ArrayLike, v: ArrayLike, a: ArrayLike) -> Array: ...
def forward_dynamics(model: Model, data: Data, q: ArrayLike, v: ArrayLike,
                     tau: ArrayLike) -> Array: ...
def forward_dynamics_crba(model: Model, data: Data, q: ArrayLike, v: ArrayLike,
                          tau: ArrayLike) -> Array: ...
def compute_momentum_and_energy(model: Model, data: Data, q: ArrayLike,
                                v: ArrayLike) -> dict[str, Any]: ...
def compute_reduced_dynamics(model: Model, data: Data, frame: Frame,
                             extra_joint_inertia: Optional[ArrayLike] = None,
                             compute_lambda: bool = True) -> tuple[Array, Array, Array]: ...
def integrate(model: Model, q: ArrayLike, dv: ArrayLike) -> Array: ...
def difference(model: Model, q0: ArrayLike, q1: ArrayLike) -> Array: ...
def normalize_configuration(model: Model, q: ArrayLike) -> Array: ...

class Measurement:
    t: float
    theta: Array
    dtheta: Array
    tau: Array
    dtau: Array
    X_WB: Array
    V_B: Array
    has_wrench: bool
    F_sensor: Array
    def __init__(self, njoints: int) -> None: ...
    def copy(self) -> Measurement: ...

class Command:
    u: Array
    def __init__(self, njoints: int) -> None: ...

class CascadeDiagnostics:
    t: float
    mode: str
    status: int
    model_updated: bool
    X_WT: Array
    X_WD: Array
    e_x: Array
    e_dot: Array
    position_error: float
    orientation_error: float
    q_hat: Array
    dq_hat: Array
    q_ref: Array
    tau_d: Array
    u: Array
    tau_f_hat: Array
    F_c: Array
    K_c: Array
    D_c: Array
    K_c_const: Array
    lambda_inv_min: float
    tank_energy: float
    tank_inflow: float
    tank_outflow: float
    tank_deficit: float
    gamma: float
    sigma: float
    V1: float
    power_applied: float

class Controller:
    type: str
    rate_hz: float
    dt: float
    status: int
    command: Command
    def activate(self, measurement: Measurement) -> None: ...
    def update(self, measurement: Measurement, dt: Optional[float] = None) -> Array: ...

class ControlCascade(Controller):
    mode: str
    diagnostics: CascadeDiagnostics
    def __init__(self, robot: Robot, params: Params = None) -> None: ...
    def set_mode(self, mode: Literal["impedance", "position"]) -> None: ...
    def set_cartesian_reference(self, X_WD: ArrayLike, V_D: Optional[ArrayLike] = None,
                                A_D: Optional[ArrayLike] = None) -> None: ...
    def set_joint_reference(self, q: ArrayLike, dq: Optional[ArrayLike] = None,
                            tau_ff: Optional[ArrayLike] = None) -> None: ...
    def set_nullspace_posture(self, q_n: ArrayLike) -> None: ...

def make_controller(robot: Robot, params: Params = None) -> Controller: ...

class PlantState:
    t: float
    q: Array
    v: Array
    theta: Array
    dtheta: Array
    friction_z: Array
    slip: Array
    u: Array
    def copy(self) -> PlantState: ...

class Plant:
    state: PlantState
    time: float
    control_dt: float
    substeps: int
    status: str
    last_error: str
    data: Data
    robot: Robot
    model: Model
    joint_torque: Array
    friction_torque: Array
    applied_torque: Array
    energy: dict[str, float]
    def __init__(self, robot: Robot, config: Params = None) -> None: ...
    def rest_state(self, q_joints: Optional[ArrayLike] = None) -> PlantState: ...
    def reset(self, state: PlantState) -> None: ...
    def sense(self, measurement: Optional[Measurement] = None) -> Measurement: ...
    def step(self, u: ArrayLike) -> str: ...
    def tcp_pose(self) -> Array: ...
    def external_wrench_on_tcp(self) -> Array: ...
    def total_momentum(self) -> Array: ...
    def run(self, steps: int, controller: Optional[Controller] = None,
            commands: Optional[ArrayLike] = None,
            reference: Optional[ArrayLike] = None) -> dict[str, Any]: ...

def rollout(robot: Robot, steps: int, plant: Union[Params, Sequence[Params]] = None,
            controller: Union[Params, Sequence[Params]] = None,
            initial_q: Optional[ArrayLike] = None, commands: Optional[ArrayLike] = None,
            reference: Optional[ArrayLike] = None, jobs: int = 0) -> dict[str, Any]: ...

class Scenario:
    name: str
    variant: str
    full_name: str
    description: str
    figure: str
    duration: float
    seed: int
    source: str
    controller_type: str
    control_rate_hz: float
    def to_yaml(self) -> str: ...
    def build_robot(self) -> Robot: ...
    def check(self) -> None: ...

class Trajectory:
    end_time: float
    stretch: float
    def evaluate(self, t: float) -> Array: ...

class ScenarioSetup:
    robot: Robot
    plant: Plant
    controller: Controller
    trajectory: Trajectory
    def __init__(self, scenario: Union[Scenario, dict[str, Any], str]) -> None: ...

def load_scenario(name_or_path: str, sets: Sequence[str] = ...) -> list[Scenario]: ...
def scenario_from_dict(dict: dict[str, Any]) -> Scenario: ...
def scenario(scenario: Union[Scenario, dict[str, Any], str],
             sets: Sequence[str] = ...) -> Scenario: ...
def builtin_scenarios() -> list[str]: ...
def builtin_campaigns() -> list[str]: ...
def scenario_schema() -> str: ...
def plan_trajectory(scenario: Scenario) -> Trajectory: ...
