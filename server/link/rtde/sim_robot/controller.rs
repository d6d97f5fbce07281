//! The simulated UR controller the three servers share: its modes, the speed command in force,
//! its registers, and the servo behind them.

use std::sync::Arc;

use crate::link::rtde::codec::{DataType, Value};
use crate::robot::JointVector;
use crate::sim::Ur5Sim;

use super::{ROBOT_MODE_RUNNING, RUNTIME_PLAYING, RUNTIME_STOPPED, SAFETY_MODE_NORMAL};
/// A running speed command: joint speeds until `until` (sim time), then rest.
#[derive(Debug, Clone, Copy)]
pub(super) struct SpeedCommand {
    pub(super) qd: JointVector,
    pub(super) until: f64,
}

/// The controller's state, shared by its servers and the physics thread.
pub(super) struct Controller {
    pub(super) sim: Ur5Sim,
    pub(super) arm: Arc<crate::robot::Arm>,
    pub(super) command: Option<SpeedCommand>,
    pub(super) runtime_state: u32,
    pub(super) input_int: [i32; 48],
    pub(super) input_double: [f64; 48],
    pub(super) output_int: [i32; 48],
    pub(super) output_double: [f64; 48],
}

impl Controller {
    pub(super) fn speedj(&mut self, qd: JointVector, t: f64) {
        let t = if t > 0.0 { t } else { f64::INFINITY };
        self.command = Some(SpeedCommand {
            qd,
            until: self.sim.time() + t,
        });
    }

    pub(super) fn stop(&mut self) {
        self.command = None;
    }

    pub(super) fn step(&mut self, dt: f64) {
        let now = self.sim.time();
        let reference = match self.command {
            Some(c) if now < c.until => c.qd,
            _ => JointVector::zeros(),
        };
        self.sim.set_speed_reference(&reference);
        self.sim.advance(dt);
    }

    /// The tool pose as UR reports it: position and rotation vector (axis × angle).
    pub(super) fn tcp_pose(&self, q: &JointVector) -> [f64; 6] {
        let pose = self.arm.pose(q);
        let iso = pose.link(self.arm.tool_link());
        let (t, r) = (iso.translation.vector, iso.rotation.scaled_axis());
        [t.x, t.y, t.z, r.x, r.y, r.z]
    }

    /// The value of output field `name` now (its type from the field table).
    pub(super) fn output(&self, name: &str, data_type: DataType) -> Value {
        let q = self.sim.q();
        let qd = self.sim.qd();
        let six = |v: JointVector| Value::Vector6d([v[0], v[1], v[2], v[3], v[4], v[5]]);
        let register = |prefix: &str| name.strip_prefix(prefix).and_then(|n| n.parse::<usize>().ok());
        match name {
            "timestamp" => Value::Double(self.sim.time()),
            "actual_q" | "target_q" => six(q),
            "actual_qd" | "target_qd" => six(qd),
            "actual_TCP_pose" | "target_TCP_pose" => Value::Vector6d(self.tcp_pose(&q)),
            "robot_mode" => Value::Int32(ROBOT_MODE_RUNNING),
            "safety_mode" | "safety_status" => Value::Int32(SAFETY_MODE_NORMAL),
            "runtime_state" => Value::Uint32(self.runtime_state),
            "speed_scaling" | "target_speed_fraction" => Value::Double(1.0),
            // Power on, program running when it is; no teach or power button pressed.
            "robot_status_bits" => Value::Uint32(1 | if self.runtime_state == RUNTIME_PLAYING { 2 } else { 0 }),
            // Normal, nothing stopped.
            "safety_status_bits" => Value::Uint32(1),
            "joint_mode" => Value::Vector6Int32([253; 6]),
            _ => {
                if let Some(i) = register("output_int_register_").filter(|i| *i < 48) {
                    Value::Int32(self.output_int[i])
                } else if let Some(i) = register("output_double_register_").filter(|i| *i < 48) {
                    Value::Double(self.output_double[i])
                } else {
                    zero(data_type)
                }
            }
        }
    }

    /// An input field written by a client.
    pub(super) fn input(&mut self, name: &str, value: &Value) {
        let register = |prefix: &str| name.strip_prefix(prefix).and_then(|n| n.parse::<usize>().ok());
        match value {
            Value::Int32(v) => {
                if let Some(i) = register("input_int_register_").filter(|i| *i < 48) {
                    self.input_int[i] = *v;
                }
            }
            Value::Double(v) => {
                if let Some(i) = register("input_double_register_").filter(|i| *i < 48) {
                    self.input_double[i] = *v;
                }
            }
            _ => {}
        }
    }

    /// ur_rtde's control script, emulated after every input package (§4.3 item 4).
    pub(super) fn run_script_command(&mut self) {
        if self.runtime_state != RUNTIME_PLAYING {
            return;
        }
        let d = self.input_double;
        match self.input_int[0] {
            0 => self.output_int[0] = 1,
            9 => {
                self.speedj(JointVector::from_column_slice(&d[0..6]), d[7]);
                self.output_int[0] = 1;
            }
            15 => {
                self.stop();
                self.output_int[0] = 2;
            }
            255 => {
                self.stop();
                self.runtime_state = RUNTIME_STOPPED;
            }
            _ => self.output_int[0] = 2,
        }
    }
}

fn zero(t: DataType) -> Value {
    match t {
        DataType::Bool => Value::Bool(false),
        DataType::Uint8 => Value::Uint8(0),
        DataType::Uint32 => Value::Uint32(0),
        DataType::Uint64 => Value::Uint64(0),
        DataType::Int32 => Value::Int32(0),
        DataType::Double => Value::Double(0.0),
        DataType::Vector3d => Value::Vector3d([0.0; 3]),
        DataType::Vector6d => Value::Vector6d([0.0; 6]),
        DataType::Vector6Int32 => Value::Vector6Int32([0; 6]),
        DataType::Vector6Uint32 => Value::Vector6Uint32([0; 6]),
    }
}
